// The LM3S6965's wiring of its OLED (the evaluation board's, as qemu-system-arm -M lm3s6965evb
// models it in hw/arm/stellaris.c): SSI0, a PL022 at 0x40008000, clocks the bytes out on PA2
// (SSI0Clk) and PA5 (SSI0Tx); GPIO PC7 is the SSD0323's D/C. The display's select is GPIO PD0,
// raised by the board at reset, which this program leaves as it is (driving PD0 as an output
// would first drop it low, which selects the SD card sharing the bus).
// A BusTransport (<fxr_panel/transport.hpp>) for the SSD0323 driver (firmware/drivers/oled/ssd0323.hpp).
#pragma once

#include <cstdint>
#include <span>

#include <fxr_panel/transport.hpp>

namespace fxr::lm3s6965 {

class Ssi0Transport {
public:
    // Clocks on (SSI0, GPIO A and C), PA2-PA5 to SSI0, PC7 an output, SSI0 as an 8-bit Motorola SPI
    // master (SPO = SPH = 0) at 50 MHz / (CPSR 2 x (1 + SCR 6)) = 3.57 MHz, under the SSD0323's
    // 4 MHz (its 250 ns serial clock cycle). qemu models no bus timing: a byte takes no time there.
    void begin();

    // Each byte out, then its answer read from the receive FIFO: the PL022 model stops clocking
    // when its 8 entries are full, and the answer is there only once the byte is out, so D/C may
    // change after write() returns. Never fails.
    bool write(std::span<const std::uint8_t> bytes);

    // D/C (PC7); the display's reset and power lines are the board's, so other lines are ignored.
    // Inline: the driver's set_line(Line::dc, ...) is one call of set_dc, and never fails.
    bool set_line(panel::Line line, bool high) {
        if (line == panel::Line::dc) set_dc(high);
        return true;
    }

    // A busy loop of about 3 cycles an iteration, counted for 50 MHz.
    void delay_us(std::uint32_t microseconds);

private:
    void set_dc(bool data);
};

}  // namespace fxr::lm3s6965
