#include "panel_emulator.hpp"

#include <cstdio>

#include <fxr_panel/commands.hpp>

namespace fxr::panel {

Module module_for(const PanelSpec& spec) {
    return {spec.controller, spec.glass_width, spec.glass_height,
            spec.bgr,        spec.invert,      spec.controller == Controller::ili9341};
}

namespace {

// The ILI9341's registers the emulator records but does not model, with their parameter counts
// (datasheet 8.3: power control A/B/1/2, power-on sequence, driver timing A/B, pump ratio, VCOM
// 1/2, frame rate, 3-gamma enable, gamma set, positive/negative gamma, entry mode, display function).
struct RecordedRegister {
    std::uint8_t code;
    std::size_t parameters;
};
constexpr RecordedRegister kIli9341Recorded[] = {{0xCB, 5}, {0xCF, 3},  {0xC0, 1},  {0xC1, 1}, {0xED, 4}, {0xE8, 3},
                                                 {0xEA, 2}, {0xF7, 1},  {0xC5, 2},  {0xC7, 1}, {0xB1, 2}, {0xF2, 1},
                                                 {0x26, 1}, {0xE0, 15}, {0xE1, 15}, {0xB7, 1}, {0xB6, 4}};

std::optional<std::size_t> recorded_parameters(Controller controller, std::uint8_t code) {
    if (controller != Controller::ili9341) return std::nullopt;
    for (const RecordedRegister& r : kIli9341Recorded) {
        if (r.code == code) return r.parameters;
    }
    return std::nullopt;
}

}  // namespace

PanelEmulator::PanelEmulator(const Module& module)
    : module_(module), gram_(static_cast<std::size_t>(kGramColumns * kGramRows)) {
    // GRAM holds noise after power-on: an xorshift pattern, so that a pixel never written shows.
    std::uint32_t state = 0x9E3779B9u;
    for (std::uint16_t& pixel : gram_) {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        pixel = static_cast<std::uint16_t>(state);
    }
}

void PanelEmulator::violation(const std::string& text) {
    violations_.push_back("t=" + std::to_string(now_us_) + " us: " + text);
}

void PanelEmulator::require_gap(const std::optional<std::uint64_t>& since, std::uint32_t gap_us, const char* rule) {
    if (since && now_us_ - *since < gap_us) {
        violation(std::string(rule) + " (" + std::to_string(now_us_ - *since) + " us < " + std::to_string(gap_us) +
                  " us)");
    }
}

void PanelEmulator::reset_registers() {
    sleeping_ = true;
    display_on_ = false;
    inverted_ = false;
    madctl_ = 0;
    colmod_ = 0x66;  // 18 bits per pixel after reset on both controllers
    xs_ = 0, xe_ = kGramColumns - 1, ys_ = 0, ye_ = kGramRows - 1;
    command_.reset();
    writing_ = false;
    high_byte_.reset();
    recorded_.clear();
}

std::vector<std::uint8_t> PanelEmulator::register_value(std::uint8_t code) const {
    for (const auto& [recorded_code, parameters] : recorded_) {
        if (recorded_code == code) return parameters;
    }
    return {};
}

bool PanelEmulator::set_line(Line line, bool high) {
    line_changes_.push_back({now_us_, line, high});
    if (line == Line::dc) {
        dc_high_ = high;
    } else if (line == Line::backlight) {
        backlight_ = high;
    } else if (high != reset_high_) {
        reset_high_ = high;
        if (!high) {
            reset_low_since_ = now_us_;
            reset_registers();
            pending_bit_count_ = 0;  // the serial interface starts a new byte
        } else {
            require_gap(reset_low_since_, cmd::kResetPulseMinUs, "reset pulse shorter than tRW");
            reset_done_at_ = now_us_;
        }
    }
    return true;
}

void PanelEmulator::delay_us(std::uint32_t microseconds) { now_us_ += microseconds; }

bool PanelEmulator::write(std::span<const std::uint8_t> bytes) {
    // Without chip select the controller samples every clock edge: the first transfer in SPI mode
    // 3 raises the clock from low to its idle level, a rising edge that shifts in one bit (MOSI
    // low), and every later byte arrives one bit late, until a reset restarts the byte.
    const bool first_edge = !module_.chip_select && !clock_idle_high_;
    clock_idle_high_ = true;
    if (in_reset()) {
        violation(std::to_string(bytes.size()) + " bytes sent while RESX is low");
        return true;
    }
    if (first_edge) {
        pending_bit_count_ = 1;
        pending_bits_ = 0;
    }
    for (const std::uint8_t byte : bytes) {
        if (pending_bit_count_ == 0) {
            byte_in(byte);
            continue;
        }
        const int n = pending_bit_count_;
        byte_in(static_cast<std::uint8_t>((pending_bits_ << (8 - n)) | (byte >> n)));
        pending_bits_ = static_cast<std::uint8_t>(byte & ((1 << n) - 1));
    }
    return true;
}

void PanelEmulator::byte_in(std::uint8_t byte) {
    if (!dc_high_) {
        begin_command(byte);
    } else if (writing_) {
        pixel_byte(byte);
    } else if (command_) {
        parameter(byte);
    } else {
        violation("a data byte without a command");
    }
}

void PanelEmulator::begin_command(std::uint8_t code) {
    require_gap(reset_done_at_, cmd::kCommandAfterResetUs, "command within 5 ms of the reset");
    require_gap(swreset_at_, cmd::kCommandAfterResetUs, "command within 5 ms of SWRESET");
    require_gap(sleep_out_at_, cmd::kCommandAfterSleepUs, "command within 5 ms of SLPOUT");
    require_gap(sleep_in_at_, cmd::kCommandAfterSleepUs, "command within 5 ms of SLPIN");
    commands_.push_back({now_us_, code, {}, 0});
    command_ = code;
    parameters_.clear();
    writing_ = false;
    high_byte_.reset();
    switch (code) {
    case cmd::kSwReset:
        reset_registers();
        swreset_at_ = now_us_;
        break;
    case cmd::kSleepOut:
        require_gap(reset_done_at_, cmd::kSleepOutAfterResetUs, "SLPOUT within 120 ms of the reset");
        require_gap(swreset_at_, cmd::kSleepOutAfterResetUs, "SLPOUT within 120 ms of SWRESET");
        sleeping_ = false;
        sleep_out_at_ = now_us_;
        break;
    case cmd::kSleepIn:
        require_gap(sleep_out_at_, cmd::kSleepInAfterSleepOutUs, "SLPIN within 120 ms of SLPOUT");
        sleeping_ = true;
        sleep_in_at_ = now_us_;
        break;
    case cmd::kInvertOn: inverted_ = true; break;
    case cmd::kInvertOff: inverted_ = false; break;
    case cmd::kDisplayOn: display_on_ = true; break;
    case cmd::kDisplayOff: display_on_ = false; break;
    case cmd::kNop:
    case cmd::kNormalOn: break;
    case cmd::kMemoryWrite:
        if ((colmod_ & 0x07) != 0x05) violation("RAMWR with COLMOD not 16 bits per pixel");
        if (xs_ > xe_ || ys_ > ye_) violation("RAMWR with an empty window");
        writing_ = true;
        x_ = xs_;
        y_ = ys_;
        break;
    case cmd::kColumnSet:
    case cmd::kRowSet:
    case cmd::kMadctl:
    case cmd::kColmod: break;  // parameters follow
    default: {
        if (recorded_parameters(module_.controller, code)) {
            std::erase_if(recorded_, [code](const auto& r) { return r.first == code; });
            recorded_.emplace_back(code, std::vector<std::uint8_t>{});
            break;
        }
        char text[48];
        std::snprintf(text, sizeof text, "unsupported command 0x%02X", code);
        violation(text);
    }
    }
}

void PanelEmulator::parameter(std::uint8_t byte) {
    parameters_.push_back(byte);
    commands_.back().parameters.push_back(byte);
    const bool is_range = *command_ == cmd::kColumnSet || *command_ == cmd::kRowSet;
    const bool is_byte = *command_ == cmd::kMadctl || *command_ == cmd::kColmod;
    const std::optional<std::size_t> recorded = recorded_parameters(module_.controller, *command_);
    const std::size_t expected = recorded ? *recorded : is_range ? 4 : is_byte ? 1 : 0;
    if (parameters_.size() > expected) {
        violation("an extra parameter byte");
        return;
    }
    if (recorded) {
        recorded_.back().second.push_back(byte);
        return;
    }
    if (parameters_.size() < expected) return;
    const auto word = [this](std::size_t i) { return (parameters_[i] << 8) | parameters_[i + 1]; };
    if (*command_ == cmd::kColumnSet) {
        xs_ = word(0);
        xe_ = word(2);
    } else if (*command_ == cmd::kRowSet) {
        ys_ = word(0);
        ye_ = word(2);
    } else if (*command_ == cmd::kMadctl) {
        madctl_ = byte;
    } else {
        colmod_ = byte;
    }
}

void PanelEmulator::pixel_byte(std::uint8_t byte) {
    ++commands_.back().pixel_bytes;
    if (!high_byte_) {
        high_byte_ = byte;
        return;
    }
    store_pixel(static_cast<std::uint16_t>((*high_byte_ << 8) | byte));
    high_byte_.reset();
}

void PanelEmulator::store_pixel(std::uint16_t pixel) {
    // The counter's (x_, y_) are logical addresses; MV exchanges them, MX/MY count from the far end.
    int column = x_, row = y_;
    if ((madctl_ & kMadctlMV) != 0) std::swap(column, row);
    if ((madctl_ & kMadctlMX) != 0) column = kGramColumns - 1 - column;
    if ((madctl_ & kMadctlMY) != 0) row = kGramRows - 1 - row;
    if (column >= 0 && column < kGramColumns && row >= 0 && row < kGramRows) {
        gram_[static_cast<std::size_t>(row * kGramColumns + column)] = pixel;
    }
    // Column first; past XE back to XS on the next row; past YE back to (XS, YS).
    if (++x_ > xe_) {
        x_ = xs_;
        if (++y_ > ye_) y_ = ys_;
    }
}

bool PanelEmulator::lit() const { return backlight_ && !in_reset() && !sleeping_ && display_on_; }

std::vector<std::uint16_t> PanelEmulator::visible() const {
    std::vector<std::uint16_t> image(static_cast<std::size_t>(module_.glass_width * module_.glass_height), 0);
    if (!lit()) return image;
    const bool swap_red_blue = ((madctl_ & kMadctlBGR) != 0) != module_.bgr_filter;
    const bool invert = inverted_ != module_.inverted_glass;
    for (int row = 0; row < module_.glass_height; ++row) {
        for (int column = 0; column < module_.glass_width; ++column) {
            const int gram_column = module_.mirrored_columns ? module_.glass_width - 1 - column : column;
            std::uint16_t p = gram_[static_cast<std::size_t>(row * kGramColumns + gram_column)];
            if (swap_red_blue) p = static_cast<std::uint16_t>((p & 0x07E0) | (p >> 11) | ((p & 0x1F) << 11));
            if (invert) p = static_cast<std::uint16_t>(~p);
            image[static_cast<std::size_t>(row * module_.glass_width + column)] = p;
        }
    }
    return image;
}

std::vector<std::uint16_t> turn_clockwise(std::span<const std::uint16_t> image, int width, int height,
                                          int quarter_turns) {
    std::vector<std::uint16_t> turned(image.begin(), image.end());
    for (int turn = 0; turn < (quarter_turns & 3); ++turn) {
        // One quarter turn clockwise: source (x, y) goes to (height - 1 - y, x) of a height x width image.
        std::vector<std::uint16_t> next(turned.size());
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                next[static_cast<std::size_t>(x * height + (height - 1 - y))] =
                    turned[static_cast<std::size_t>(y * width + x)];
            }
        }
        turned.swap(next);
        std::swap(width, height);
    }
    return turned;
}

}  // namespace fxr::panel
