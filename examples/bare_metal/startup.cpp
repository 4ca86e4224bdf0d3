// Start-up for the bare-metal examples: the vector table, and a reset handler that sets up C++'s
// memory (.data copied from flash, .bss zeroed, static constructors run) and calls main(). Symbols
// named __* come from cortex_m.ld.
#include <cstdint>

int main();

extern "C" {
extern std::uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[], __stack_top[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
[[noreturn]] void reset_handler();
}

void reset_handler() {
    for (std::uint32_t *from = __data_load, *to = __data_start; to < __data_end;) *to++ = *from++;
    for (std::uint32_t* word = __bss_start; word < __bss_end;) *word++ = 0;
    for (void (**constructor)() = __init_array_start; constructor < __init_array_end; ++constructor) (*constructor)();
    main();
    for (;;) {}
}

// The initial stack pointer and the reset vector; the other exceptions are not enabled.
extern "C" [[gnu::section(".vectors"), gnu::used]] constinit const void* const vector_table[2] = {
    __stack_top, reinterpret_cast<const void*>(&reset_handler)};
