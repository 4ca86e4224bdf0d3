// A panel emulator: a Transport that decodes the byte stream as an ST7789 / ILI9341 does (DC level,
// RESX, SWRESET, SLPIN/SLPOUT, COLMOD, MADCTL MY/MX/MV/BGR, INVON/INVOFF, DISPON/DISPOFF, CASET,
// RASET, RAMWR with the address counter wrapping inside the window) into an emulated GRAM, shows
// what the glass would, and keeps a virtual clock advanced by the delays so that the datasheet's
// timing rules can be checked.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "panel_geometry.hpp"
#include "transport.hpp"

namespace fxr::panel {

// The module as built: what the driver's settings must match for a correct picture.
struct Module {
    Controller controller;
    int glass_width;      // visible GRAM columns 0..glass_width-1
    int glass_height;     // visible GRAM rows 0..glass_height-1
    bool bgr_filter;      // colour filter B,G,R: colours right only with MADCTL BGR set
    bool inverted_glass;  // shows inverted levels: colours right only after INVON
};

// The module a spec is right for.
Module module_for(const PanelSpec& spec);

class PanelEmulator final : public Transport {
public:
    explicit PanelEmulator(const Module& module);

    Problem write(std::span<const std::uint8_t> bytes) override;
    Problem set_line(Line line, bool high) override;
    void delay_us(std::uint32_t microseconds) override;

    // What a viewer sees, glass_width x glass_height RGB565 in the native orientation: GRAM through
    // the colour order and inversion, or black (0) unless lit().
    std::vector<std::uint16_t> visible() const;
    // Backlight on, out of reset, awake and the display on.
    bool lit() const;
    bool backlight_on() const { return backlight_; }
    bool in_reset() const { return !reset_high_; }
    bool display_on() const { return display_on_ && !in_reset(); }

    struct CommandRecord {
        std::uint64_t time_us;
        std::uint8_t code;
        std::vector<std::uint8_t> parameters;  // for RAMWR only the count is kept, in pixel_bytes
        std::size_t pixel_bytes = 0;
    };
    struct LineRecord {
        std::uint64_t time_us;
        Line line;
        bool high;
    };
    const std::vector<CommandRecord>& commands() const { return commands_; }
    const std::vector<LineRecord>& line_changes() const { return line_changes_; }
    // Each broken datasheet rule (timing, bytes in reset, a write without a window, an unknown
    // command), as a message with the virtual time.
    const std::vector<std::string>& violations() const { return violations_; }
    std::uint64_t now_us() const { return now_us_; }

private:
    void reset_registers();
    void begin_command(std::uint8_t code);
    void parameter(std::uint8_t byte);
    void pixel_byte(std::uint8_t byte);
    void store_pixel(std::uint16_t pixel);
    void require_gap(const std::optional<std::uint64_t>& since, std::uint32_t gap_us, const char* rule);
    void violation(const std::string& text);

    Module module_;
    std::vector<std::uint16_t> gram_;  // kGramColumns x kGramRows, row-major in physical order
    std::uint64_t now_us_ = 0;
    bool dc_high_ = true;
    bool reset_high_ = true;
    bool backlight_ = false;
    std::optional<std::uint64_t> reset_low_since_, reset_done_at_, swreset_at_, sleep_out_at_, sleep_in_at_;
    // Registers.
    bool sleeping_ = true, display_on_ = false, inverted_ = false;
    std::uint8_t madctl_ = 0, colmod_ = 0x66;
    int xs_ = 0, xe_ = kGramColumns - 1, ys_ = 0, ye_ = kGramRows - 1;
    // Command decoding: the current command and its parameters so far; the RAMWR counter.
    std::optional<std::uint8_t> command_;
    std::vector<std::uint8_t> parameters_;
    bool writing_ = false;
    int x_ = 0, y_ = 0;
    std::optional<std::uint8_t> high_byte_;
    std::vector<CommandRecord> commands_;
    std::vector<LineRecord> line_changes_;
    std::vector<std::string> violations_;
};

// `image` (width x height) turned `quarter_turns` times clockwise; the result is height x width
// for an odd count.
std::vector<std::uint16_t> turn_clockwise(std::span<const std::uint16_t> image, int width, int height, int quarter_turns);

} // namespace fxr::panel
