// A Transport of fxr-panel on Linux (spidev + libgpiod, the emulator, the tests' wrappers): its
// failures carry a message, which the program prints where the library's drivers only report
// PanelStatus::write_failed or line_failed.
#pragma once

#include <string>

#include <fxr_panel/transport.hpp>

namespace fxr::panel {

class HostTransport : public Transport {
public:
    // Why the last write or set_line that returned false failed (empty if none did).
    virtual const std::string& failure() const = 0;

protected:
    ~HostTransport() = default;
};

}  // namespace fxr::panel
