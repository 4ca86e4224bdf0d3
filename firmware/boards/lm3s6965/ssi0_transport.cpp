#include "ssi0_transport.hpp"

namespace fxr::lm3s6965 {
namespace {

// A memory-mapped register.
inline volatile std::uint32_t& reg(std::uint32_t address) {
    return *reinterpret_cast<volatile std::uint32_t*>(address);
}

// System control: run-mode clock gating (LM3S6965 data sheet, "System Control").
constexpr std::uint32_t kRcgc1 = 0x400FE104;  // bit 4: SSI0
constexpr std::uint32_t kRcgc2 = 0x400FE108;  // bit 0: GPIO A, bit 2: GPIO C
constexpr std::uint32_t kGpioA = 0x40004000;
constexpr std::uint32_t kGpioC = 0x40006000;
// GPIO registers (offsets): data at base + (mask << 2) touches the pins of `mask` only.
constexpr std::uint32_t kGpioDir = 0x400, kGpioAfsel = 0x420, kGpioDen = 0x51C;
constexpr std::uint32_t kPc7 = 1u << 7;
constexpr std::uint32_t kPc7Data = kGpioC + (kPc7 << 2);  // 0x40006200
constexpr std::uint32_t kSsiPins = 0x3Cu;                 // PA2 clock, PA3 frame, PA4 receive, PA5 transmit

// SSI0, an Arm PL022.
constexpr std::uint32_t kSsi0 = 0x40008000;
constexpr std::uint32_t kCr0 = kSsi0 + 0x00, kCr1 = kSsi0 + 0x04, kDr = kSsi0 + 0x08, kSr = kSsi0 + 0x0C,
                        kCpsr = kSsi0 + 0x10;
constexpr std::uint32_t kSrTransmitNotFull = 1u << 1, kSrReceiveNotEmpty = 1u << 2;
constexpr std::uint32_t kCr0Format = 0x07;  // 8-bit frames, Motorola SPI, SPO = SPH = 0
constexpr std::uint32_t kCr0Scr = 6u << 8;  // serial clock rate: divide by 1 + 6
constexpr std::uint32_t kCr1Enable = 0x02;  // SSE, master

}  // namespace

void Ssi0Transport::begin() {
    reg(kRcgc1) = reg(kRcgc1) | (1u << 4);
    reg(kRcgc2) = reg(kRcgc2) | 0x5u;
    reg(kGpioA + kGpioAfsel) = reg(kGpioA + kGpioAfsel) | kSsiPins;
    reg(kGpioA + kGpioDen) = reg(kGpioA + kGpioDen) | kSsiPins;
    reg(kGpioC + kGpioDir) = reg(kGpioC + kGpioDir) | kPc7;
    reg(kGpioC + kGpioDen) = reg(kGpioC + kGpioDen) | kPc7;
    reg(kCr1) = 0;  // disabled while it is set up
    reg(kCr0) = kCr0Scr | kCr0Format;
    reg(kCpsr) = 2;
    reg(kCr1) = kCr1Enable;
}

bool Ssi0Transport::write(std::span<const std::uint8_t> bytes) {
    for (const std::uint8_t byte : bytes) {
        while ((reg(kSr) & kSrTransmitNotFull) == 0) {}
        reg(kDr) = byte;
        while ((reg(kSr) & kSrReceiveNotEmpty) == 0) {}
        const std::uint32_t answer = reg(kDr);  // read to empty the FIFO
        (void)answer;
    }
    return true;
}

void Ssi0Transport::set_dc(bool data) { reg(kPc7Data) = data ? kPc7 : 0u; }

void Ssi0Transport::delay_us(std::uint32_t microseconds) {
    for (std::uint32_t i = 0; i < microseconds * 17; ++i) asm volatile("");
}

}  // namespace fxr::lm3s6965
