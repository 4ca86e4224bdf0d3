// A Transport in front of another that counts what goes over the bus: bytes, writes, and spidev
// transfers (a write is split into transfers of at most bufsiz bytes).
#pragma once

#include <cstddef>
#include <cstdint>

#include "host_transport.hpp"

namespace fxr::panel {

struct BusCounts {
    std::uint64_t bytes = 0;
    std::uint64_t transfers = 0;
};

class CountingTransport final : public HostTransport {
public:
    CountingTransport(HostTransport& inner, std::size_t bufsiz) : inner_(inner), bufsiz_(bufsiz) {}

    bool write(std::span<const std::uint8_t> bytes) override {
        counts_.bytes += bytes.size();
        counts_.transfers += (bytes.size() + bufsiz_ - 1) / bufsiz_;
        return inner_.write(bytes);
    }
    bool set_line(Line line, bool high) override { return inner_.set_line(line, high); }
    void delay_us(std::uint32_t microseconds) override { inner_.delay_us(microseconds); }
    const std::string& failure() const override { return inner_.failure(); }

    const BusCounts& counts() const { return counts_; }

private:
    HostTransport& inner_;
    std::size_t bufsiz_;
    BusCounts counts_;
};

}  // namespace fxr::panel
