// Start-up of the Cortex-M3: the vector table at address 0 and the reset handler, which sets up
// C++'s memory (.data copied from flash, .bss zeroed, static constructors run) and calls main().
// Symbols named __* come from the linker script mps2_an385.ld.
#include <cstdint>

#include "semihosting.hpp"

extern "C" {
extern std::uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[], __stack_top[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int main();
[[noreturn]] void reset_handler();
[[noreturn]] void fault_handler();
}

namespace {

using Handler = void (*)();

// ARMv7-M's vector table: the initial stack pointer, then the 15 system exceptions (reset, NMI,
// HardFault, MemManage, BusFault, UsageFault, 4 reserved, SVCall, DebugMonitor, reserved, PendSV,
// SysTick). No interrupt is enabled, so the external interrupt entries are left out.
struct VectorTable {
    const void* initial_stack_pointer;
    Handler exceptions[15];
};

}  // namespace

extern "C" [[gnu::section(".vectors"), gnu::used]] constinit const VectorTable vector_table = {
    __stack_top,
    {reset_handler, fault_handler, fault_handler, fault_handler, fault_handler, fault_handler, nullptr, nullptr,
     nullptr, nullptr, fault_handler, fault_handler, nullptr, fault_handler, fault_handler}};

void reset_handler() {
#if defined(__ARM_FP)
    // Built for the FPU (-mfloat-abi=hard: the twin on the Cortex-M4F): grant full access to
    // coprocessors 10 and 11 (CPACR bits 20-23) before any float instruction, which would otherwise
    // fault (UsageFault NOCP); the barriers make the new access rights apply to what follows.
    volatile std::uint32_t& cpacr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88);
    cpacr = cpacr | (0xFu << 20);
    asm volatile("dsb\n\tisb" ::: "memory");
#endif
    for (std::uint32_t *from = __data_load, *to = __data_start; to < __data_end;) *to++ = *from++;
    for (std::uint32_t* word = __bss_start; word < __bss_end;) *word++ = 0;
    for (void (**constructor)() = __init_array_start; constructor < __init_array_end; ++constructor) (*constructor)();
    fxr::baremetal::exit(main() == 0);
}

// Any fault (or an unexpected exception) ends the run as a failure, with a word on the console.
void fault_handler() {
    fxr::baremetal::write0("fault: the program took an exception\n");
    fxr::baremetal::exit(false);
}
