// A panel emulator: a Transport that decodes the byte stream as an ST7789 / ILI9341 does (DC level,
// RESX, NOP, SWRESET, SLPIN/SLPOUT, COLMOD, MADCTL MY/MX/MV/BGR, INVON/INVOFF, DISPON/DISPOFF,
// CASET, RASET, RAMWR with the address counter wrapping inside the window; the ILI9341's power,
// VCOM, frame-rate and gamma registers) into an emulated GRAM, shows what the glass would as the
// module mounts it, and keeps a virtual clock advanced by the delays so that the datasheet's
// timing rules can be checked. A module without chip select sees the bus's bits as the
// controller's shift register does: the clock's first edge in SPI mode 3 counts as a bit.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <fxr_panel/geometry.hpp>

#include "host_transport.hpp"

namespace fxr::panel {

// The module as built: what the driver's settings must match for a correct picture.
struct Module {
    Controller controller;
    int glass_width;          // visible GRAM columns 0..glass_width-1
    int glass_height;         // visible GRAM rows 0..glass_height-1
    bool bgr_filter;          // colour filter B,G,R: colours right only with MADCTL BGR set
    bool inverted_glass;      // shows inverted levels: colours right only after INVON
    bool mirrored_columns;    // GRAM column 0 at the viewer's right (the common ILI9341 modules)
    bool chip_select = true;  // false: CS tied low, the controller counts bits from its reset on
};

// The module a spec is right for: the spec's glass, colour order and inversion, mounted as the
// controller's common modules are (fxr_panel/controller.hpp, ControllerDescriptor::madctl_order).
Module module_for(const PanelSpec& spec);

class PanelEmulator final : public HostTransport {
public:
    explicit PanelEmulator(const Module& module);

    // Never fail: what the controller would make of the stream is in violations().
    bool write(std::span<const std::uint8_t> bytes) override;
    bool set_line(Line line, bool high) override;
    void delay_us(std::uint32_t microseconds) override;
    const std::string& failure() const override { return no_failure_; }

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
    // The last parameters written to a register without an effect on the picture here (the
    // ILI9341's power, VCOM, frame-rate, gamma, entry-mode and display-function registers); empty
    // when never written since the reset.
    std::vector<std::uint8_t> register_value(std::uint8_t code) const;
    const std::vector<LineRecord>& line_changes() const { return line_changes_; }
    // Each broken datasheet rule (timing, bytes in reset, a write without a window, an unknown
    // command), as a message with the virtual time.
    const std::vector<std::string>& violations() const { return violations_; }
    std::uint64_t now_us() const { return now_us_; }

private:
    void reset_registers();
    void byte_in(std::uint8_t byte);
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
    // Registers only recorded: code -> parameters, from a table of the module's controller.
    std::vector<std::pair<std::uint8_t, std::vector<std::uint8_t>>> recorded_;
    // The serial interface without chip select: bits of the next byte already shifted in.
    bool clock_idle_high_ = false;  // SPI mode 3's idle level, reached at the first transfer
    int pending_bit_count_ = 0;
    std::uint8_t pending_bits_ = 0;
    std::vector<CommandRecord> commands_;
    std::vector<LineRecord> line_changes_;
    std::vector<std::string> violations_;
    std::string no_failure_;
};

// `image` (width x height) turned `quarter_turns` times clockwise; the result is height x width
// for an odd count.
std::vector<std::uint16_t> turn_clockwise(std::span<const std::uint16_t> image, int width, int height,
                                          int quarter_turns);

}  // namespace fxr::panel
