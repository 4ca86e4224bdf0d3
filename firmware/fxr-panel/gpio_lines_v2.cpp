// GpioLines on libgpiod 2.x: line settings, a line config and a request config build one request
// for all the lines (gpiod_chip_request_lines).
#include <gpiod.h>

#include <cerrno>
#include <memory>

#include "gpio_lines.hpp"

namespace fxr::panel {

namespace {

template <typename T, void (*Free)(T*)>
struct Freer {
    void operator()(T* p) const { Free(p); }
};
using ChipHandle = std::unique_ptr<gpiod_chip, Freer<gpiod_chip, gpiod_chip_close>>;
using RequestHandle = std::unique_ptr<gpiod_line_request, Freer<gpiod_line_request, gpiod_line_request_release>>;
using SettingsHandle = std::unique_ptr<gpiod_line_settings, Freer<gpiod_line_settings, gpiod_line_settings_free>>;
using LineConfigHandle = std::unique_ptr<gpiod_line_config, Freer<gpiod_line_config, gpiod_line_config_free>>;
using ChipInfoHandle = std::unique_ptr<gpiod_chip_info, Freer<gpiod_chip_info, gpiod_chip_info_free>>;
using RequestConfigHandle =
    std::unique_ptr<gpiod_request_config, Freer<gpiod_request_config, gpiod_request_config_free>>;

class GpioLinesV2 final : public GpioLines {
public:
    GpioLinesV2(ChipHandle chip, RequestHandle request, std::string chip_path, const LineOffsets& offsets)
        : chip_(std::move(chip)),
          request_(std::move(request)),
          chip_path_(std::move(chip_path)),
          offsets_{offsets.dc, offsets.reset, offsets.backlight} {}

    host::Result<> set(Line line, bool high) override {
        const std::optional<unsigned>& offset = offsets_[static_cast<int>(line)];
        if (!offset) return {};
        if (gpiod_line_request_set_value(request_.get(), *offset,
                                         high ? GPIOD_LINE_VALUE_ACTIVE : GPIOD_LINE_VALUE_INACTIVE) != 0) {
            return host::fail(gpio_error("cannot set line " + std::to_string(*offset) + " of " + chip_path_, errno));
        }
        return {};
    }

private:
    ChipHandle chip_;  // declared first: closed after the request is released
    RequestHandle request_;
    std::string chip_path_;
    std::optional<unsigned> offsets_[3];  // by Line
};

// Adds `offset` as an output starting at `high` to `config`.
bool add_output(gpiod_line_config* config, std::optional<unsigned> offset, bool high) {
    if (!offset) return true;
    const SettingsHandle settings(gpiod_line_settings_new());
    if (!settings || gpiod_line_settings_set_direction(settings.get(), GPIOD_LINE_DIRECTION_OUTPUT) != 0 ||
        gpiod_line_settings_set_output_value(settings.get(),
                                             high ? GPIOD_LINE_VALUE_ACTIVE : GPIOD_LINE_VALUE_INACTIVE) != 0) {
        return false;
    }
    return gpiod_line_config_add_line_settings(config, &*offset, 1, settings.get()) == 0;
}

}  // namespace

const char* GpioLines::api() { return "libgpiod 2.x"; }

host::Result<> GpioLines::read_label(const std::string& chip_path, std::string& label) {
    const ChipHandle chip(gpiod_chip_open(chip_path.c_str()));
    if (!chip) return host::fail(gpio_error("cannot open GPIO chip " + chip_path, errno));
    const ChipInfoHandle info(gpiod_chip_get_info(chip.get()));
    if (!info) return host::fail(gpio_error("cannot read the label of GPIO chip " + chip_path, errno));
    label = gpiod_chip_info_get_label(info.get());
    return {};
}

host::Result<> GpioLines::open(const std::string& chip_path, const LineOffsets& offsets,
                               std::unique_ptr<GpioLines>& lines) {
    ChipHandle chip(gpiod_chip_open(chip_path.c_str()));
    if (!chip) return host::fail(gpio_error("cannot open GPIO chip " + chip_path, errno));
    std::string names = std::to_string(offsets.dc);
    if (offsets.reset) names += ", " + std::to_string(*offsets.reset);
    if (offsets.backlight) names += ", " + std::to_string(*offsets.backlight);
    const std::string what = "cannot request lines " + names + " of " + chip_path + " as outputs";
    const LineConfigHandle line_config(gpiod_line_config_new());
    const RequestConfigHandle request_config(gpiod_request_config_new());
    if (!line_config || !request_config || !add_output(line_config.get(), offsets.dc, true) ||
        !add_output(line_config.get(), offsets.reset, true) ||
        !add_output(line_config.get(), offsets.backlight, false)) {
        return host::fail(gpio_error(what, errno));
    }
    gpiod_request_config_set_consumer(request_config.get(), "fxr-panel");
    RequestHandle request(gpiod_chip_request_lines(chip.get(), request_config.get(), line_config.get()));
    if (!request) return host::fail(gpio_error(what, errno));
    lines = std::make_unique<GpioLinesV2>(std::move(chip), std::move(request), chip_path, offsets);
    return {};
}

}  // namespace fxr::panel
