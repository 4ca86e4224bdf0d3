#include "semihosting.hpp"

#include <cstdint>

namespace fxr::baremetal {
namespace {

constexpr std::uint32_t kSysWrite0 = 0x04;
constexpr std::uint32_t kSysGetCmdline = 0x15;
constexpr std::uint32_t kSysExit = 0x18;
constexpr std::uint32_t kApplicationExit = 0x20026;
constexpr std::uint32_t kRunTimeErrorUnknown = 0x20023;

// The request's result (r0).
std::uint32_t call(std::uint32_t operation, std::uintptr_t argument) {
    std::uint32_t result;
    asm volatile("mov r0, %1\n\tmov r1, %2\n\tbkpt 0xAB\n\tmov %0, r0"
                 : "=r"(result)
                 : "r"(operation), "r"(argument)
                 : "r0", "r1", "memory");
    return result;
}

} // namespace

void write0(const char* text) { call(kSysWrite0, reinterpret_cast<std::uintptr_t>(text)); }

bool get_cmdline(char* text, unsigned size) {
    // The block the request reads and updates: the buffer and its size, then the length written.
    std::uintptr_t block[2] = {reinterpret_cast<std::uintptr_t>(text), size};
    return size > 0 && call(kSysGetCmdline, reinterpret_cast<std::uintptr_t>(block)) == 0;
}

void exit(bool success) {
    call(kSysExit, success ? kApplicationExit : kRunTimeErrorUnknown);
    for (;;) {
    }
}

} // namespace fxr::baremetal
