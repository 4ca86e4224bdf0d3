// Shared by the firmware tests: the panels under test, the expected glass image of a frame, and
// a transport that fails on purpose.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "panel_geometry.hpp"
#include "transport.hpp"

namespace fxr::panel::test {

struct PanelCase {
    Controller controller;
    int glass_width, glass_height;
};
inline constexpr PanelCase kPanelCases[] = {
    {Controller::st7789, 240, 240}, {Controller::st7789, 240, 320}, {Controller::ili9341, 240, 320}};

inline PanelSpec spec_for(const PanelCase& c, int rotation) {
    PanelSpec spec = default_spec(c.controller);
    spec.glass_width = c.glass_width;
    spec.glass_height = c.glass_height;
    spec.rotation = rotation;
    return spec;
}

// Where frame pixel (x, y) must appear on the glass (native orientation, gw x gh) in each
// rotation, written out per rotation from the datasheets' MADCTL description: the frame turned
// `rotation` quarter turns clockwise.
inline std::vector<std::uint16_t> expected_glass(const std::vector<std::uint16_t>& frame, int gw, int gh, int rotation) {
    std::vector<std::uint16_t> glass(frame.size());
    const int fw = rotation % 2 == 0 ? gw : gh, fh = rotation % 2 == 0 ? gh : gw;
    for (int y = 0; y < fh; ++y) {
        for (int x = 0; x < fw; ++x) {
            int column = 0, row = 0;
            switch (rotation) {
            case 0: column = x, row = y; break;
            case 1: column = gw - 1 - y, row = x; break;
            case 2: column = gw - 1 - x, row = gh - 1 - y; break;
            default: column = y, row = gh - 1 - x; break;
            }
            glass[static_cast<std::size_t>(row * gw + column)] = frame[static_cast<std::size_t>(y * fw + x)];
        }
    }
    return glass;
}

// Passes everything on to `inner`, but fails the call numbered `fail_at` (writes and line sets
// counted together from 1; 0: none) and, when `stays_broken`, every write after it (a dead SPI
// bus whose GPIO lines still work).
class FailingTransport final : public Transport {
public:
    FailingTransport(Transport& inner, int fail_at, bool stays_broken)
        : inner_(inner), fail_at_(fail_at), stays_broken_(stays_broken) {}

    Problem write(std::span<const std::uint8_t> bytes) override {
        if (auto problem = fail("SPI transfer failed", true)) return problem;
        return inner_.write(bytes);
    }
    Problem set_line(Line line, bool high) override {
        if (auto problem = fail("cannot set line", false)) return problem;
        return inner_.set_line(line, high);
    }
    void delay_us(std::uint32_t microseconds) override { inner_.delay_us(microseconds); }
    int calls() const { return calls_; }

private:
    Problem fail(const char* what, bool is_write) {
        ++calls_;
        if (calls_ == fail_at_ || (stays_broken_ && is_write && fail_at_ > 0 && calls_ > fail_at_)) {
            return std::string(what) + " (injected at call " + std::to_string(calls_) + ")";
        }
        return std::nullopt;
    }

    Transport& inner_;
    int fail_at_;
    bool stays_broken_;
    int calls_ = 0;
};

} // namespace fxr::panel::test
