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

    Problem request(Line line, std::optional<unsigned> offset, bool high) {
        if (!offset) return std::nullopt;
        const std::string what = "cannot request line " + std::to_string(*offset) + " of " + chip_path_ + " as output";
        gpiod_line* handle = gpiod_chip_get_line(chip_.get(), *offset);
        if (handle == nullptr) return gpio_error(what, errno);
        if (gpiod_line_request_output(handle, "fxr-panel", high ? 1 : 0) != 0) return gpio_error(what, errno);
        lines_[static_cast<int>(line)] = LineRequest(handle);
        return std::nullopt;
    }

    Problem set(Line line, bool high) override {
        gpiod_line* handle = lines_[static_cast<int>(line)].get();
        if (handle == nullptr) return std::nullopt;
        if (gpiod_line_set_value(handle, high ? 1 : 0) != 0) {
            return gpio_error("cannot set line " + std::to_string(gpiod_line_offset(handle)) + " of " + chip_path_,
                              errno);
        }
        return std::nullopt;
    }

private:
    ChipHandle chip_;  // declared first: closed after the lines are released
    std::string chip_path_;
    LineRequest lines_[3];  // by Line
};

}  // namespace

const char* GpioLines::api() { return "libgpiod 1.x"; }

Problem GpioLines::read_label(const std::string& chip_path, std::string& label) {
    const ChipHandle chip(gpiod_chip_open(chip_path.c_str()));
    if (!chip) return gpio_error("cannot open GPIO chip " + chip_path, errno);
    label = gpiod_chip_label(chip.get());
    return std::nullopt;
}

Problem GpioLines::open(const std::string& chip_path, const LineOffsets& offsets, std::unique_ptr<GpioLines>& lines) {
    ChipHandle chip(gpiod_chip_open(chip_path.c_str()));
    if (!chip) return gpio_error("cannot open GPIO chip " + chip_path, errno);
    auto v1 = std::make_unique<GpioLinesV1>(std::move(chip), chip_path);
    if (auto problem = v1->request(Line::dc, offsets.dc, true)) return problem;
    if (auto problem = v1->request(Line::reset, offsets.reset, true)) return problem;
    if (auto problem = v1->request(Line::backlight, offsets.backlight, false)) return problem;
    lines = std::move(v1);
    return std::nullopt;
}

}  // namespace fxr::panel
