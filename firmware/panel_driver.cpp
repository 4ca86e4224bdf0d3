#include "panel_driver.hpp"

#include "commands.hpp"

namespace fxr::panel {

PanelDriver::PanelDriver(Transport& transport, const PanelSpec& spec)
    : transport_(transport), spec_(spec), geometry_(panel::geometry(spec)) {}

Problem PanelDriver::command(std::uint8_t code, std::span<const std::uint8_t> parameters) {
    if (auto problem = transport_.set_line(Line::dc, false)) return problem;
    const std::uint8_t bytes[1] = {code};
    if (auto problem = transport_.write(bytes)) return problem;
    if (auto problem = transport_.set_line(Line::dc, true)) return problem;
    if (parameters.empty()) return std::nullopt;
    return transport_.write(parameters);
}

Problem PanelDriver::start() {
    if (auto problem = transport_.set_line(Line::backlight, false)) return problem;
    // A NOP before the reset pulse: on a module without chip select (SPI mode 3) the first transfer
    // raises the clock to its idle level, an edge the controller counts as a bit; the reset then
    // starts its byte afresh, so every later byte arrives whole.
    if (auto problem = command(cmd::kNop)) return problem;
    // Reset pulse: RESX low for twice tRW, then the 120 ms the controller needs before SLPOUT.
    if (auto problem = transport_.set_line(Line::reset, false)) return problem;
    transport_.delay_us(2 * cmd::kResetPulseMinUs);
    if (auto problem = transport_.set_line(Line::reset, true)) return problem;
    transport_.delay_us(cmd::kSleepOutAfterResetUs);
    // SWRESET as well: a board without a reset line, or a controller left in an odd state.
    if (auto problem = command(cmd::kSwReset)) return problem;
    transport_.delay_us(cmd::kSleepOutAfterResetUs);
    if (spec_.controller == Controller::ili9341) {
        for (const cmd::RegisterWrite& r : cmd::kIli9341PowerBlock) {
            if (auto problem = command(r.code, std::span(r.parameters, r.count))) return problem;
        }
    }
    if (auto problem = command(cmd::kSleepOut)) return problem;
    // 5 ms would do for the next command; 120 ms lets the supply settle and allows SLPIN at any time.
    transport_.delay_us(cmd::kSleepInAfterSleepOutUs);
    const std::uint8_t colmod[1] = {cmd::kColmodRgb565};
    if (auto problem = command(cmd::kColmod, colmod)) return problem;
    const std::uint8_t madctl[1] = {geometry_.madctl};
    if (auto problem = command(cmd::kMadctl, madctl)) return problem;
    if (auto problem = command(spec_.invert ? cmd::kInvertOn : cmd::kInvertOff)) return problem;
    return command(cmd::kNormalOn);
}

Problem PanelDriver::address_range(std::uint8_t code, int first, int last) {
    const auto high = [](int v) { return static_cast<std::uint8_t>(v >> 8); };
    const auto low = [](int v) { return static_cast<std::uint8_t>(v & 0xFF); };
    const std::uint8_t range[4] = {high(first), low(first), high(last), low(last)};
    return command(code, range);
}

Problem PanelDriver::write_window(const Window& window, std::span<const std::uint16_t> frame) {
    const int cx = geometry_.column_offset, ry = geometry_.row_offset;
    if (auto problem = address_range(cmd::kColumnSet, window.x0 + cx, window.x1 + cx)) return problem;
    if (auto problem = address_range(cmd::kRowSet, window.y0 + ry, window.y1 + ry)) return problem;
    if (auto problem = command(cmd::kMemoryWrite)) return problem;
    pixel_bytes_.resize(window_bytes(window) - kWindowOpenBytes);
    std::size_t out = 0;
    for (int y = window.y0; y <= window.y1; ++y) {
        const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(geometry_.width);
        for (int x = window.x0; x <= window.x1; ++x) {
            const std::uint16_t pixel = frame[row + static_cast<std::size_t>(x)];
            pixel_bytes_[out++] = static_cast<std::uint8_t>(pixel >> 8);
            pixel_bytes_[out++] = static_cast<std::uint8_t>(pixel & 0xFF);
        }
    }
    return transport_.write(pixel_bytes_);
}

Problem PanelDriver::display_on() {
    if (auto problem = command(cmd::kDisplayOn)) return problem;
    return transport_.set_line(Line::backlight, true);
}

Problem PanelDriver::stop() {
    if (auto problem = transport_.set_line(Line::backlight, false)) return problem;
    if (auto problem = command(cmd::kDisplayOff)) return problem;
    // start() waited 120 ms after SLPOUT, so SLPIN may follow at once; 5 ms after it the
    // controller has stopped its internal oscillator and may lose power.
    if (auto problem = command(cmd::kSleepIn)) return problem;
    transport_.delay_us(cmd::kCommandAfterSleepUs);
    return std::nullopt;
}

void PanelDriver::force_off() {
    (void)transport_.set_line(Line::backlight, false);
    (void)command(cmd::kDisplayOff);
    (void)transport_.set_line(Line::reset, false);
}

} // namespace fxr::panel
