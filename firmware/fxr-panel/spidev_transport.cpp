#include "spidev_transport.hpp"

#include <fcntl.h>
#include <linux/spi/spidev.h>
#include <sys/ioctl.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>

namespace fxr::panel {

namespace {

std::string device_error(const std::string& what, int error_number) {
    std::string text = what + ": " + std::strerror(error_number);
    if (error_number == ENOENT) text += " (is SPI enabled? dtparam=spi=on in config.txt, then reboot)";
    if (error_number == EACCES || error_number == EPERM) text += " (add the user to the spi group, or run as root)";
    if (error_number == ENOTTY || error_number == EINVAL) text += " (not a spidev device)";
    return text;
}

}  // namespace

std::size_t read_spidev_bufsiz(const char* path) {
    std::ifstream file(path);
    std::size_t bufsiz = 0;
    if (file >> bufsiz && bufsiz > 0) return bufsiz;
    return kDefaultSpidevBufsiz;
}

host::Result<> open_spidev(const std::string& device, std::uint32_t speed_hz, std::uint8_t mode, UniqueFd& fd) {
    UniqueFd opened(::open(device.c_str(), O_RDWR | O_CLOEXEC));
    if (!opened) return host::fail(device_error("cannot open " + device, errno));
    std::uint8_t bits = 8;
    if (::ioctl(opened.get(), SPI_IOC_WR_MODE, &mode) != 0)
        return host::fail(device_error("cannot set SPI mode on " + device, errno));
    if (::ioctl(opened.get(), SPI_IOC_WR_BITS_PER_WORD, &bits) != 0) {
        return host::fail(device_error("cannot set 8 bits per word on " + device, errno));
    }
    if (::ioctl(opened.get(), SPI_IOC_WR_MAX_SPEED_HZ, &speed_hz) != 0) {
        return host::fail(device_error("cannot set " + std::to_string(speed_hz) + " Hz on " + device, errno));
    }
    fd = std::move(opened);
    return {};
}

host::Result<> SpidevTransport::open(const SpidevSettings& settings, std::unique_ptr<SpidevTransport>& transport) {
    UniqueFd fd;
    if (auto r = open_spidev(settings.device, settings.speed_hz, settings.mode, fd); !r) return r;
    std::unique_ptr<SpidevTransport> opened(
        new SpidevTransport(std::move(fd), settings.device, settings.speed_hz, read_spidev_bufsiz()));
    const std::vector<FoundChip> chips = list_gpio_chips("/dev", GpioLines::read_label);
    std::string chip_path;
    if (auto r = choose_gpio_chip(chips, settings.gpiochip, chip_path); !r) return r;
    if (auto r = GpioLines::open(chip_path, settings.lines, opened->lines_); !r) return r;
    transport = std::move(opened);
    return {};
}

bool SpidevTransport::write(std::span<const std::uint8_t> bytes) {
    while (!bytes.empty()) {
        const std::size_t length = std::min(bytes.size(), bufsiz_);
        spi_ioc_transfer transfer{};
        transfer.tx_buf = reinterpret_cast<std::uintptr_t>(bytes.data());
        transfer.len = static_cast<std::uint32_t>(length);
        transfer.speed_hz = speed_hz_;
        transfer.bits_per_word = 8;
        if (::ioctl(fd_.get(), SPI_IOC_MESSAGE(1), &transfer) < 0) {
            failure_ =
                device_error("SPI transfer of " + std::to_string(length) + " bytes on " + device_ + " failed", errno);
            return false;
        }
        bytes = bytes.subspan(length);
    }
    return true;
}

bool SpidevTransport::set_line(Line line, bool high) {
    if (host::Result<> r = lines_->set(line, high); !r) {
        failure_ = std::move(r).error();
        return false;
    }
    return true;
}

void SpidevTransport::delay_us(std::uint32_t microseconds) {
    timespec left{static_cast<std::time_t>(microseconds / 1'000'000),
                  static_cast<long>(microseconds % 1'000'000) * 1000};
    while (::nanosleep(&left, &left) != 0 && errno == EINTR) {}
}

}  // namespace fxr::panel
