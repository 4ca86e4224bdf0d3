// The controller commands the driver and the emulator use. ST7789 and ILI9341 share these codes
// (MIPI DCS); ILI9341 calls RASET "PASET".
#pragma once

#include <cstdint>

namespace fxr::panel::cmd {

inline constexpr std::uint8_t kSwReset = 0x01;  // software reset: registers to defaults, sleep in
inline constexpr std::uint8_t kSleepIn = 0x10;
inline constexpr std::uint8_t kSleepOut = 0x11;
inline constexpr std::uint8_t kNormalOn = 0x13;  // normal display mode (partial mode off)
inline constexpr std::uint8_t kInvertOff = 0x20;
inline constexpr std::uint8_t kInvertOn = 0x21;
inline constexpr std::uint8_t kDisplayOff = 0x28;
inline constexpr std::uint8_t kDisplayOn = 0x29;
inline constexpr std::uint8_t kColumnSet = 0x2A;  // CASET: XS, XE, 16-bit big-endian each
inline constexpr std::uint8_t kRowSet = 0x2B;     // RASET / PASET: YS, YE
inline constexpr std::uint8_t kMemoryWrite = 0x2C;  // RAMWR: pixels from (XS, YS) on
inline constexpr std::uint8_t kMadctl = 0x36;     // memory data access control (see panel_geometry.hpp)
inline constexpr std::uint8_t kColmod = 0x3A;     // interface pixel format

// COLMOD 0x55: 65K colours on the RGB interface (bits 6:4 = 101) and 16 bits per pixel on the
// serial interface (bits 2:0 = 101): RGB565, sent high byte first.
inline constexpr std::uint8_t kColmodRgb565 = 0x55;

// Datasheet timing (ST7789V 9.1.2/9.1.12, ILI9341 8.2.2/8.2.12, reset timing 15.4 and 19.3.4), in us.
inline constexpr std::uint32_t kResetPulseMinUs = 10;         // tRW: RESX low at least 10 us
inline constexpr std::uint32_t kCommandAfterResetUs = 5000;   // after reset/SWRESET: 5 ms before any command
inline constexpr std::uint32_t kSleepOutAfterResetUs = 120000;  // and 120 ms before SLPOUT
inline constexpr std::uint32_t kCommandAfterSleepUs = 5000;   // after SLPOUT/SLPIN: 5 ms before any command
inline constexpr std::uint32_t kSleepInAfterSleepOutUs = 120000;  // SLPIN at least 120 ms after SLPOUT

} // namespace fxr::panel::cmd
