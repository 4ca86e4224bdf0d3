// The real transport: Linux spidev for the bus, libgpiod (gpio_lines.hpp) for DC, RESET and the
// backlight.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "gpio_chip.hpp"
#include "gpio_lines.hpp"
#include "host_transport.hpp"
#include "result.hpp"
#include "unique_fd.hpp"

namespace fxr::panel {

struct SpidevSettings {
    std::string device;  // /dev/spidevB.C
    std::uint32_t speed_hz;
    std::uint8_t mode;     // SPI mode 0..3 (CPOL, CPHA)
    ChipRequest gpiochip;  // the chip by device, label or both
    LineOffsets lines;
};

// The spidev driver's largest transfer: /sys/module/spidev/parameters/bufsiz, 4096 when unreadable.
inline constexpr std::size_t kDefaultSpidevBufsiz = 4096;
std::size_t read_spidev_bufsiz(const char* path = "/sys/module/spidev/parameters/bufsiz");

class SpidevTransport final : public HostTransport {
public:
    // Opens the device (mode, 8 bits per word, max speed set by ioctl), finds the GPIO chip
    // (choose_gpio_chip over /dev's chips) and requests the lines. A
    // failure's message names the device and the reason, with a hint for a missing device
    // (SPI not enabled) or a missing permission; everything opened so far is closed again.
    static host::Result<> open(const SpidevSettings& settings, std::unique_ptr<SpidevTransport>& transport);

    // One SPI_IOC_MESSAGE per bufsiz bytes.
    bool write(std::span<const std::uint8_t> bytes) override;
    bool set_line(Line line, bool high) override;
    void delay_us(std::uint32_t microseconds) override;
    const std::string& failure() const override { return failure_; }

    std::size_t bufsiz() const { return bufsiz_; }

private:
    SpidevTransport(UniqueFd fd, std::string device, std::uint32_t speed_hz, std::size_t bufsiz)
        : fd_(std::move(fd)), device_(std::move(device)), speed_hz_(speed_hz), bufsiz_(bufsiz) {}

    UniqueFd fd_;
    std::string device_;
    std::uint32_t speed_hz_;
    std::size_t bufsiz_;
    std::unique_ptr<GpioLines> lines_;
    std::string failure_;
};

// Opens and configures the spidev device alone (for SpidevTransport::open and its tests).
host::Result<> open_spidev(const std::string& device, std::uint32_t speed_hz, std::uint8_t mode, UniqueFd& fd);

}  // namespace fxr::panel
