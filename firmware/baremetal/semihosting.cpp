#include "semihosting.hpp"

#include <cstdint>

namespace fxr::baremetal {
namespace {

constexpr std::uint32_t kSysWrite0 = 0x04;
constexpr std::uint32_t kSysExit = 0x18;
constexpr std::uint32_t kApplicationExit = 0x20026;
constexpr std::uint32_t kRunTimeErrorUnknown = 0x20023;

void call(std::uint32_t operation, std::uintptr_t argument) {
    asm volatile("mov r0, %0\n\tmov r1, %1\n\tbkpt 0xAB" : : "r"(operation), "r"(argument) : "r0", "r1", "memory");
}

} // namespace

void write0(const char* text) { call(kSysWrite0, reinterpret_cast<std::uintptr_t>(text)); }

void exit(bool success) {
    call(kSysExit, success ? kApplicationExit : kRunTimeErrorUnknown);
    for (;;) {
    }
}

} // namespace fxr::baremetal
