#include <fxr_panel/driver.hpp>

#include <fxr_panel/commands.hpp>

#include "try.hpp"

namespace fxr::panel {

PanelDriver::PanelDriver(Transport& transport, const PanelSpec& spec, std::span<std::uint8_t> bus_buffer)
    : transport_(transport), spec_(spec), geometry_(panel::geometry(spec)), bus_buffer_(bus_buffer) {}

PanelStatus PanelDriver::set_line(Line line, bool high) {
    return transport_.set_line(line, high) ? PanelStatus::ok : PanelStatus::line_failed;
}

PanelStatus PanelDriver::flush() {
    if (buffered_ == 0) return PanelStatus::ok;
    const std::size_t count = buffered_;
    buffered_ = 0;
    return transport_.write(bus_buffer_.first(count)) ? PanelStatus::ok : PanelStatus::write_failed;
}

PanelStatus PanelDriver::command(std::uint8_t code, std::span<const std::uint8_t> parameters) {
    FXR_PANEL_TRY(flush());   // the pixels before it, in order
    window_pixels_left_ = 0;  // any command ends RAMWR's pixels
    FXR_PANEL_TRY(set_line(Line::dc, false));
    const std::uint8_t bytes[1] = {code};
    if (!transport_.write(bytes)) return PanelStatus::write_failed;
    FXR_PANEL_TRY(set_line(Line::dc, true));
    if (parameters.empty()) return PanelStatus::ok;
    return transport_.write(parameters) ? PanelStatus::ok : PanelStatus::write_failed;
}

PanelStatus PanelDriver::start() {
    FXR_PANEL_TRY(check_spec(spec_));
    if (bus_buffer_.empty()) return PanelStatus::storage_too_small;
    FXR_PANEL_TRY(set_line(Line::backlight, false));
    // A NOP before the reset pulse: on a module without chip select (SPI mode 3) the first transfer
    // raises the clock to its idle level, an edge the controller counts as a bit; the reset then
    // starts its byte afresh, so every later byte arrives whole.
    FXR_PANEL_TRY(command(cmd::kNop));
    // Reset pulse: RESX low for twice tRW, then the 120 ms the controller needs before SLPOUT.
    FXR_PANEL_TRY(set_line(Line::reset, false));
    transport_.delay_us(2 * cmd::kResetPulseMinUs);
    FXR_PANEL_TRY(set_line(Line::reset, true));
    transport_.delay_us(cmd::kSleepOutAfterResetUs);
    // SWRESET as well: a board without a reset line, or a controller left in an odd state.
    FXR_PANEL_TRY(command(cmd::kSwReset));
    transport_.delay_us(cmd::kSleepOutAfterResetUs);
    if (spec_.controller == Controller::ili9341) {
        for (const cmd::RegisterWrite& r : cmd::kIli9341PowerBlock)
            FXR_PANEL_TRY(command(r.code, std::span(r.parameters, r.count)));
    }
    FXR_PANEL_TRY(command(cmd::kSleepOut));
    // 5 ms would do for the next command; 120 ms lets the supply settle and allows SLPIN at any time.
    transport_.delay_us(cmd::kSleepInAfterSleepOutUs);
    const std::uint8_t colmod[1] = {cmd::kColmodRgb565};
    FXR_PANEL_TRY(command(cmd::kColmod, colmod));
    const std::uint8_t madctl[1] = {geometry_.madctl};
    FXR_PANEL_TRY(command(cmd::kMadctl, madctl));
    FXR_PANEL_TRY(command(spec_.invert ? cmd::kInvertOn : cmd::kInvertOff));
    return command(cmd::kNormalOn);
}

PanelStatus PanelDriver::address_range(std::uint8_t code, int first, int last) {
    // Two 16-bit addresses, high byte first.
    const auto high = [](int v) { return static_cast<std::uint8_t>(v >> 8); };
    const auto low = [](int v) { return static_cast<std::uint8_t>(v & 0xFF); };
    const std::uint8_t range[4] = {high(first), low(first), high(last), low(last)};
    return command(code, range);
}

PanelStatus PanelDriver::open_window(const Window& w) {
    if (w.x0 < 0 || w.y0 < 0 || w.x0 > w.x1 || w.y0 > w.y1 || w.x1 >= geometry_.width || w.y1 >= geometry_.height) {
        return PanelStatus::window_outside_frame;
    }
    const int cx = geometry_.column_offset, ry = geometry_.row_offset;
    FXR_PANEL_TRY(address_range(cmd::kColumnSet, w.x0 + cx, w.x1 + cx));
    FXR_PANEL_TRY(address_range(cmd::kRowSet, w.y0 + ry, w.y1 + ry));
    FXR_PANEL_TRY(command(cmd::kMemoryWrite));
    window_pixels_left_ = static_cast<std::size_t>(w.width()) * static_cast<std::size_t>(w.height());
    return PanelStatus::ok;
}

PanelStatus PanelDriver::write_pixels(std::span<const std::uint16_t> pixels) {
    if (pixels.size() > window_pixels_left_) return PanelStatus::pixels_beyond_window;
    window_pixels_left_ -= pixels.size();
    for (const std::uint16_t pixel : pixels) {
        // RGB565 on the wire (COLMOD 0x55): high byte first.
        for (const std::uint8_t byte :
             {static_cast<std::uint8_t>(pixel >> 8), static_cast<std::uint8_t>(pixel & 0xFF)}) {
            bus_buffer_[buffered_++] = byte;
            if (buffered_ == bus_buffer_.size()) FXR_PANEL_TRY(flush());
        }
    }
    return window_pixels_left_ == 0 ? flush() : PanelStatus::ok;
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
    return set_line(Line::backlight, true);
}

PanelStatus PanelDriver::stop() {
    FXR_PANEL_TRY(set_line(Line::backlight, false));
    FXR_PANEL_TRY(command(cmd::kDisplayOff));
    // start() waited 120 ms after SLPOUT, so SLPIN may follow at once; 5 ms after it the
    // controller has stopped its internal oscillator and may lose power.
    FXR_PANEL_TRY(command(cmd::kSleepIn));
    transport_.delay_us(cmd::kCommandAfterSleepUs);
    return PanelStatus::ok;
}

void PanelDriver::force_off() {
    buffered_ = 0;
    (void)transport_.set_line(Line::backlight, false);
    (void)command(cmd::kDisplayOff);
    (void)transport_.set_line(Line::reset, false);
}

}  // namespace fxr::panel
