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

}  // namespace

void write0(const char* text) { call(kSysWrite0, reinterpret_cast<std::uintptr_t>(text)); }

bool command_line(char* text, std::size_t size) {
    // The parameter block: the buffer and its size in bytes, which the debugger sets to the length.
    std::uintptr_t block[2] = {reinterpret_cast<std::uintptr_t>(text), size};
    return call(kSysGetCmdline, reinterpret_cast<std::uintptr_t>(block)) == 0;
}

void hex64(std::uint64_t value, char* text) {
    for (int i = 15; i >= 0; --i, value >>= 4) text[i] = "0123456789abcdef"[value & 0xF];
    text[16] = '\0';
}

void decimal(std::uint32_t value, char* text) {
    char digits[10];
    int n = 0;
    do {
        digits[n++] = static_cast<char>('0' + value % 10);
        value /= 10;
    } while (value != 0);
    for (int i = 0; i < n; ++i) text[i] = digits[n - 1 - i];
    text[n] = '\0';
}

void exit(bool success) {
    call(kSysExit, success ? kApplicationExit : kRunTimeErrorUnknown);
    for (;;) {}
}

}  // namespace fxr::baremetal
