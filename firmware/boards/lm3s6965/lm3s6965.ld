/* Linker script for the TI (Luminary Micro) Stellaris LM3S6965: a Cortex-M3 with 256 KB of flash at
 * 0x00000000 and 64 KB of SRAM at 0x20000000 (the data sheet's memory map; qemu-system-arm
 * -M lm3s6965evb models the same, hw/arm/stellaris.c). The vector table and code run from flash;
 * .data is stored in flash after the constants and copied to SRAM by reset_handler
 * (firmware/boards/cortex-m/startup.cpp) and .bss is zeroed. The stack comes first in SRAM, below .data: one
 * that grows past its STACK_SIZE bytes leaves the SRAM and faults (fault_handler) instead of
 * overwriting .data. The link fails if the stack, .data and .bss do not fit the 64 KB, or the image
 * the 256 KB (the MEMORY regions' lengths).
 */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 256K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 64K
}

ENTRY(reset_handler)

/* The deepest the program's stack goes is what each frame line reports ("stack N bytes",
 * main.cpp's high-water mark); 4 KB leaves room over it. */
STACK_SIZE = 4K;

SECTIONS
{
    .text :
    {
        KEEP(*(.vectors))
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > FLASH

    /* libgcc's helpers carry unwind tables even though nothing here unwinds. */
    .ARM.exidx : { *(.ARM.exidx .ARM.exidx.* .gnu.linkonce.armexidx.*) } > FLASH

    .init_array :
    {
        . = ALIGN(4);
        __init_array_start = .;
        KEEP(*(SORT(.init_array.*)))
        KEEP(*(.init_array))
        __init_array_end = .;
    } > FLASH

    .stack (NOLOAD) :
    {
        __stack_bottom = .;
        . = . + STACK_SIZE;
        . = ALIGN(8);
        __stack_top = .;
    } > RAM

    .data :
    {
        . = ALIGN(4);
        __data_start = .;
        *(.data .data.*)
        . = ALIGN(4);
        __data_end = .;
    } > RAM AT > FLASH
    __data_load = LOADADDR(.data);

    .bss (NOLOAD) :
    {
        . = ALIGN(4);
        __bss_start = .;
        *(.bss .bss.*)
        *(COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > RAM
}
