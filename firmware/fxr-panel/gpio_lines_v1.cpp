// GpioLines on libgpiod 1.x: one request per line (gpiod_line_request_output).
#include <gpiod.h>

#include <cerrno>
#include <memory>

#include "gpio_lines.hpp"

namespace fxr::panel {

namespace {

struct ChipCloser {
    void operator()(gpiod_chip* chip) const { gpiod_chip_close(chip); }
};
using ChipHandle = std::unique_ptr<gpiod_chip, ChipCloser>;

struct LineReleaser {
    void operator()(gpiod_line* line) const { gpiod_line_release(line); }
};
using LineRequest = std::unique_ptr<gpiod_line, LineReleaser>;

class GpioLinesV1 final : public GpioLines {
public:
    GpioLinesV1(ChipHandle chip, std::string chip_path) : chip_(std::move(chip)), chip_path_(std::move(chip_path)) {}

    host::Result<> request(Line line, std::optional<unsigned> offset, bool high) {
        if (!offset) return {};
        const std::string what = "cannot request line " + std::to_string(*offset) + " of " + chip_path_ + " as output";
        gpiod_line* handle = gpiod_chip_get_line(chip_.get(), *offset);
        if (handle == nullptr) return host::fail(gpio_error(what, errno));
        if (gpiod_line_request_output(handle, "fxr-panel", high ? 1 : 0) != 0)
            return host::fail(gpio_error(what, errno));
        lines_[static_cast<int>(line)] = LineRequest(handle);
        return {};
    }

    host::Result<> set(Line line, bool high) override {
        gpiod_line* handle = lines_[static_cast<int>(line)].get();
        if (handle == nullptr) return {};
        if (gpiod_line_set_value(handle, high ? 1 : 0) != 0) {
            return host::fail(gpio_error(
                "cannot set line " + std::to_string(gpiod_line_offset(handle)) + " of " + chip_path_, errno));
        }
        return {};
    }

private:
    ChipHandle chip_;  // declared first: closed after the lines are released
    std::string chip_path_;
    LineRequest lines_[3];  // by Line
};

}  // namespace

const char* GpioLines::api() { return "libgpiod 1.x"; }

host::Result<> GpioLines::read_label(const std::string& chip_path, std::string& label) {
    const ChipHandle chip(gpiod_chip_open(chip_path.c_str()));
    if (!chip) return host::fail(gpio_error("cannot open GPIO chip " + chip_path, errno));
    label = gpiod_chip_label(chip.get());
    return {};
}

host::Result<> GpioLines::open(const std::string& chip_path, const LineOffsets& offsets,
                               std::unique_ptr<GpioLines>& lines) {
    ChipHandle chip(gpiod_chip_open(chip_path.c_str()));
    if (!chip) return host::fail(gpio_error("cannot open GPIO chip " + chip_path, errno));
    auto v1 = std::make_unique<GpioLinesV1>(std::move(chip), chip_path);
    if (auto r = v1->request(Line::dc, offsets.dc, true); !r) return r;
    if (auto r = v1->request(Line::reset, offsets.reset, true); !r) return r;
    if (auto r = v1->request(Line::backlight, offsets.backlight, false); !r) return r;
    lines = std::move(v1);
    return {};
}

}  // namespace fxr::panel
