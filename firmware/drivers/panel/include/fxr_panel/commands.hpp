// The ST7789 / ILI9341 commands the driver (and fxr-panel's emulator) use. The two controllers
// share these codes (MIPI DCS); ILI9341 calls RASET "PASET".
#pragma once

#include <cstdint>

namespace fxr::panel::cmd {

inline constexpr std::uint8_t kNop = 0x00;
inline constexpr std::uint8_t kSwReset = 0x01;  // software reset: registers to defaults, sleep in
inline constexpr std::uint8_t kSleepIn = 0x10;
inline constexpr std::uint8_t kSleepOut = 0x11;
inline constexpr std::uint8_t kNormalOn = 0x13;  // normal display mode (partial mode off)
inline constexpr std::uint8_t kInvertOff = 0x20;
inline constexpr std::uint8_t kInvertOn = 0x21;
inline constexpr std::uint8_t kDisplayOff = 0x28;
inline constexpr std::uint8_t kDisplayOn = 0x29;
inline constexpr std::uint8_t kColumnSet = 0x2A;    // CASET: XS, XE, 16-bit big-endian each
inline constexpr std::uint8_t kRowSet = 0x2B;       // RASET / PASET: YS, YE
inline constexpr std::uint8_t kMemoryWrite = 0x2C;  // RAMWR: pixels from (XS, YS) on
inline constexpr std::uint8_t kMadctl = 0x36;       // memory data access control (see geometry.hpp)
inline constexpr std::uint8_t kColmod = 0x3A;       // interface pixel format

// COLMOD 0x55: 65K colours on the RGB interface (bits 6:4 = 101) and 16 bits per pixel on the
// serial interface (bits 2:0 = 101): RGB565, sent high byte first.
inline constexpr std::uint8_t kColmodRgb565 = 0x55;

// The ILI9341's power, VCOM, frame-rate and gamma block, sent after the reset and before SLPOUT
// as the module vendors' sequence has it (the Linux kernel's drm/tiny/ili9341.c, Adafruit's and
// TFT_eSPI's drivers send the same values): power control B and A, power-on sequence, driver
// timing A and B, pump ratio, power control 1 (GVDD 4.60 V) and 2, VCOM 1 and 2, frame rate
// (70 Hz), 3-gamma off, gamma curve 1 and its positive and negative corrections, entry mode,
// display function control.
struct RegisterWrite {
    std::uint8_t code;
    std::uint8_t count;
    std::uint8_t parameters[15];
};
inline constexpr RegisterWrite kIli9341PowerBlock[] = {
    {0xCF, 3, {0x00, 0xC1, 0x30}},
    {0xED, 4, {0x64, 0x03, 0x12, 0x81}},
    {0xE8, 3, {0x85, 0x00, 0x78}},
    {0xCB, 5, {0x39, 0x2C, 0x00, 0x34, 0x02}},
    {0xF7, 1, {0x20}},
    {0xEA, 2, {0x00, 0x00}},
    {0xC0, 1, {0x23}},
    {0xC1, 1, {0x10}},
    {0xC5, 2, {0x3E, 0x28}},
    {0xC7, 1, {0x86}},
    {0xB1, 2, {0x00, 0x1B}},
    {0xF2, 1, {0x00}},
    {0x26, 1, {0x01}},
    {0xE0, 15, {0x0F, 0x31, 0x2B, 0x0C, 0x0E, 0x08, 0x4E, 0xF1, 0x37, 0x07, 0x10, 0x03, 0x0E, 0x09, 0x00}},
    {0xE1, 15, {0x00, 0x0E, 0x14, 0x03, 0x11, 0x07, 0x31, 0xC1, 0x48, 0x08, 0x0F, 0x0C, 0x31, 0x36, 0x0F}},
    {0xB7, 1, {0x07}},
    {0xB6, 4, {0x08, 0x82, 0x27, 0x00}},
};

// Datasheet timing (ST7789V 9.1.2/9.1.12, ILI9341 8.2.2/8.2.12, reset timing 15.4 and 19.3.4), in us.
inline constexpr std::uint32_t kResetPulseMinUs = 10;             // tRW: RESX low at least 10 us
inline constexpr std::uint32_t kCommandAfterResetUs = 5000;       // after reset/SWRESET: 5 ms before any command
inline constexpr std::uint32_t kSleepOutAfterResetUs = 120000;    // and 120 ms before SLPOUT
inline constexpr std::uint32_t kCommandAfterSleepUs = 5000;       // after SLPOUT/SLPIN: 5 ms before any command
inline constexpr std::uint32_t kSleepInAfterSleepOutUs = 120000;  // SLPIN at least 120 ms after SLPOUT

}  // namespace fxr::panel::cmd
