// Arm semihosting (the "Semihosting for AArch32 and AArch64" specification): the program asks the
// debugger, here qemu -semihosting, to print and to stop. On ARMv7-M a request is `bkpt 0xAB` with
// the operation number in r0 and its argument in r1.
#pragma once

#include <cstddef>
#include <cstdint>

namespace fxr::baremetal {

// SYS_WRITE0 (0x04): writes a NUL-terminated string to the debugger's console.
void write0(const char* text);

// SYS_GET_CMDLINE (0x15): the command line into `text` (`size` bytes, NUL included), false when
// it does not fit or the debugger has none. qemu gives the -kernel file's name, then -append's text.
bool command_line(char* text, std::size_t size);

// Numbers as text for write0: lower-case hexadecimal, 16 digits, into `text` (17 bytes); decimal
// into `text` (11 bytes).
void hex64(std::uint64_t value, char* text);
void decimal(std::uint32_t value, char* text);

// SYS_EXIT (0x18) with reason ADP_Stopped_ApplicationExit (0x20026) when `success`, else
// ADP_Stopped_RunTimeErrorUnknown (0x20023): qemu then exits with status 0 or 1.
[[noreturn]] void exit(bool success);

}  // namespace fxr::baremetal
