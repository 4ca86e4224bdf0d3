#include <fxr_panel/driver.hpp>

#include <fxr_panel/commands.hpp>

#include "try.hpp"

namespace fxr::panel {

PanelDriver::PanelDriver(Transport& transport, const PanelSpec& spec, std::span<std::uint8_t> bus_buffer)
    : bus_(transport, bus_buffer), spec_(spec), geometry_(panel::geometry(spec)) {}

PanelStatus PanelDriver::command(std::uint8_t code, std::span<const std::uint8_t> parameters) {
    FXR_PANEL_TRY(bus_.flush());  // the pixels before it, in order
    window_pixels_left_ = 0;      // any command ends RAMWR's pixels
    return bus_.command(code, parameters);
}

PanelStatus PanelDriver::start() {
    FXR_PANEL_TRY(check_spec(spec_));
    if (!bus_.has_buffer()) return PanelStatus::storage_too_small;
    FXR_PANEL_TRY(bus_.set_line(Line::backlight, false));
    // A NOP before the reset pulse: on a module without chip select (SPI mode 3) the first transfer
    // raises the clock to its idle level, an edge the controller counts as a bit; the reset then
    // starts its byte afresh, so every later byte arrives whole.
    FXR_PANEL_TRY(command(cmd::kNop));
    // Reset pulse: RESX low for twice tRW, then the 120 ms the controller needs before SLPOUT.
    FXR_PANEL_TRY(bus_.set_line(Line::reset, false));
    bus_.delay_us(2 * cmd::kResetPulseMinUs);
    FXR_PANEL_TRY(bus_.set_line(Line::reset, true));
    bus_.delay_us(cmd::kSleepOutAfterResetUs);
    // SWRESET as well: a board without a reset line, or a controller left in an odd state.
    FXR_PANEL_TRY(command(cmd::kSwReset));
    bus_.delay_us(cmd::kSleepOutAfterResetUs);
    for (const cmd::RegisterWrite& r : descriptor(spec_.controller).init)
        FXR_PANEL_TRY(command(r.code, std::span(r.parameters, r.count)));
    FXR_PANEL_TRY(command(cmd::kSleepOut));
    // 5 ms would do for the next command; 120 ms lets the supply settle and allows SLPIN at any time.
    bus_.delay_us(cmd::kSleepInAfterSleepOutUs);
    const std::uint8_t colmod[1] = {cmd::kColmodRgb565};
    FXR_PANEL_TRY(command(cmd::kColmod, colmod));
    const std::uint8_t madctl[1] = {geometry_.madctl};
    FXR_PANEL_TRY(command(cmd::kMadctl, madctl));
    FXR_PANEL_TRY(command(spec_.invert ? cmd::kInvertOn : cmd::kInvertOff));
    return command(cmd::kNormalOn);
}

PanelStatus PanelDriver::open_window(const Window& w) {
    if (w.x0 < 0 || w.y0 < 0 || w.x0 > w.x1 || w.y0 > w.y1 || w.x1 >= geometry_.width || w.y1 >= geometry_.height) {
        return PanelStatus::window_outside_frame;
    }
    const int cx = geometry_.column_offset, ry = geometry_.row_offset;
    FXR_PANEL_TRY(bus_.address_range(cmd::kColumnSet, w.x0 + cx, w.x1 + cx));
    FXR_PANEL_TRY(bus_.address_range(cmd::kRowSet, w.y0 + ry, w.y1 + ry));
    FXR_PANEL_TRY(command(cmd::kMemoryWrite));
    window_pixels_left_ = static_cast<std::size_t>(w.width()) * static_cast<std::size_t>(w.height());
    return PanelStatus::ok;
}

PanelStatus PanelDriver::write_pixels(std::span<const std::uint16_t> pixels) {
    if (pixels.size() > window_pixels_left_) return PanelStatus::pixels_beyond_window;
    window_pixels_left_ -= pixels.size();
    FXR_PANEL_TRY(bus_.pixels(pixels));
    return window_pixels_left_ == 0 ? bus_.flush() : PanelStatus::ok;
}

PanelStatus PanelDriver::write_window(const Window& window, std::span<const std::uint16_t> rows, int first_row) {
    const std::size_t width = static_cast<std::size_t>(geometry_.width);
    const int rows_held = static_cast<int>(rows.size() / width);
    if (window.y0 < first_row || window.y1 >= first_row + rows_held) return PanelStatus::rows_out_of_order;
    FXR_PANEL_TRY(open_window(window));
    for (int y = window.y0; y <= window.y1; ++y) {
        const std::size_t row = static_cast<std::size_t>(y - first_row) * width;
        FXR_PANEL_TRY(write_pixels(
            rows.subspan(row + static_cast<std::size_t>(window.x0), static_cast<std::size_t>(window.width()))));
    }
    return PanelStatus::ok;
}

PanelStatus PanelDriver::display_on() {
    FXR_PANEL_TRY(command(cmd::kDisplayOn));
    return bus_.set_line(Line::backlight, true);
}

PanelStatus PanelDriver::stop() {
    FXR_PANEL_TRY(bus_.set_line(Line::backlight, false));
    FXR_PANEL_TRY(command(cmd::kDisplayOff));
    // start() waited 120 ms after SLPOUT, so SLPIN may follow at once; 5 ms after it the
    // controller has stopped its internal oscillator and may lose power.
    FXR_PANEL_TRY(command(cmd::kSleepIn));
    bus_.delay_us(cmd::kCommandAfterSleepUs);
    return PanelStatus::ok;
}

void PanelDriver::force_off() {
    bus_.drop();
    (void)bus_.set_line(Line::backlight, false);
    (void)command(cmd::kDisplayOff);
    (void)bus_.set_line(Line::reset, false);
}

}  // namespace fxr::panel
