/* Linker script for qemu-system-arm -M mps2-an385 (Arm AN385: a Cortex-M3 on the MPS2 FPGA board).
 * Its memory, as qemu models it (qemu's hw/arm/mps2.c, docs/system/arm/mps2.rst):
 *   0x00000000 - 0x003FFFFF  4 MB ZBT SSRAM1: vector table, code, constants ("flash": qemu's -kernel
 *                            loads the ELF here, and the core fetches the initial SP and reset
 *                            vector from address 0)
 *   0x00400000 - 0x007FFFFF  mirror of SSRAM1 (unused)
 *   0x01000000 - 0x01003FFF  16 KB FPGA block RAM (unused)
 *   0x20000000 - 0x203FFFFF  4 MB ZBT SSRAM2/3: .data, .bss (frame, depth buffer, scratch), stack
 *   0x21000000 - 0x21FFFFFF  16 MB PSRAM (unused)
 * .data is stored in flash after the constants and copied to RAM by reset_handler (startup.cpp).
 */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(reset_handler)

STACK_SIZE = 64K;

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

    __stack_top = ORIGIN(RAM) + LENGTH(RAM);
    ASSERT(__bss_end + STACK_SIZE <= __stack_top, "RAM overflow: .data + .bss leave less than STACK_SIZE for the stack")
}
