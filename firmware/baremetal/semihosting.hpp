// Arm semihosting (the "Semihosting for AArch32 and AArch64" specification): the program asks the
// debugger, here qemu -semihosting, to print and to stop. On ARMv7-M a request is `bkpt 0xAB` with
// the operation number in r0 and its argument in r1.
#pragma once

namespace fxr::baremetal {

// SYS_WRITE0 (0x04): writes a NUL-terminated string to the debugger's console.
void write0(const char* text);

// SYS_GET_CMDLINE (0x15): the command line qemu passes (-semihosting-config arg=..., or the
// -kernel file and -append), NUL-terminated, into `text` of `size` bytes. False if it does not fit
// or the debugger has none.
bool get_cmdline(char* text, unsigned size);

// SYS_EXIT (0x18) with reason ADP_Stopped_ApplicationExit (0x20026) when `success`, else
// ADP_Stopped_RunTimeErrorUnknown (0x20023): qemu then exits with status 0 or 1.
[[noreturn]] void exit(bool success);

} // namespace fxr::baremetal
