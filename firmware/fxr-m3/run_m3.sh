#!/usr/bin/env bash
# Runs the Cortex-M3 program under qemu's model of the MPS2 AN385 board: semihosting output on
# stdout, qemu's own messages on stderr, the exit status the program's SYS_EXIT gives (0 or 1;
# 124 after TIMEOUT seconds, default 120). Extra arguments go to qemu (bench/arm_counts.sh adds tracing and -append);
# FXR_QEMU_BOARD picks another board of the same memory map (mps2-an386: the Cortex-M4).
# Usage: firmware/fxr-m3/run_m3.sh ELF [QEMU_ARGS...]
set -uo pipefail
elf=$1
shift
exec timeout "${TIMEOUT:-120}" qemu-system-arm -M "${FXR_QEMU_BOARD:-mps2-an385}" -nographic -monitor none -serial none \
    -chardev stdio,id=console -semihosting-config enable=on,target=native,chardev=console \
    "$@" -kernel "$elf"
