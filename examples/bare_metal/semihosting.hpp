// Arm semihosting, the few calls the example's qemu build needs: open a file on the host, write to
// it, close it, end the run. A debugger or qemu (-semihosting-config enable=on,target=native)
// answers the `bkpt 0xAB` each call executes; on a board without one it would stop the CPU, so only
// fxr_bare_metal_qemu.elf uses it (FXR_EXAMPLE_SEMIHOSTING).
#pragma once

#include <cstddef>
#include <cstdint>

namespace semihosting {

// One call: the operation in r0, its parameter block in r1, the answer back in r0.
inline std::int32_t call(std::uint32_t operation, const void* parameters) {
    register std::uint32_t r0 asm("r0") = operation;
    register const void* r1 asm("r1") = parameters;
    asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return static_cast<std::int32_t>(r0);
}

// SYS_OPEN for writing, in binary ("wb": mode 5): a handle, or -1.
inline std::int32_t open_for_writing(const char* name, std::size_t length) {
    const std::uint32_t block[3] = {reinterpret_cast<std::uintptr_t>(name), 5, static_cast<std::uint32_t>(length)};
    return call(0x01, block);
}

// SYS_WRITE: true when every byte was written (the call answers the count not written).
inline bool write(std::int32_t handle, const void* bytes, std::size_t count) {
    const std::uint32_t block[3] = {static_cast<std::uint32_t>(handle), reinterpret_cast<std::uintptr_t>(bytes),
                                    static_cast<std::uint32_t>(count)};
    return call(0x05, block) == 0;
}

inline bool close(std::int32_t handle) {
    const std::uint32_t block[1] = {static_cast<std::uint32_t>(handle)};
    return call(0x02, block) == 0;
}

// SYS_EXIT: ADP_Stopped_ApplicationExit (0x20026) ends qemu with status 0; any other reason
// (ADP_Stopped_RunTimeErrorUnknown, 0x20023) with status 1.
[[noreturn]] inline void exit(bool success) {
    call(0x18, reinterpret_cast<const void*>(static_cast<std::uintptr_t>(success ? 0x20026 : 0x20023)));
    for (;;) {}
}

}  // namespace semihosting
