#!/usr/bin/env bash
# examples/bare_metal as its README runs it: fxr_bare_metal_qemu.elf (built for the Cortex-M0+ by the
# M0+ build, the fixture cross_m0plus) under qemu's mps2-an385 (a Cortex-M3, which runs
# ARMv6-M code) with semihosting writes its first frame to teapot.ppm and ends with status 0; the
# frame is fxr render's of the same teapot, byte for byte.
# Usage: bare_metal_qemu_test.sh ELF PATH/TO/fxr TEST_DATA_DIR
set -uo pipefail
elf=$(realpath "$1") fxr=$(realpath "$2") data=$(realpath "$3")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
command -v qemu-system-arm >/dev/null || fail "qemu-system-arm not found (scripts/install-deps.sh)"
[ -f "$elf" ] || fail "no $elf (the cross_build_m0plus build makes it)"
timeout 120 qemu-system-arm -M mps2-an385 -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native -kernel "$elf" >qemu.out 2>&1
status=$?
[ "$status" -eq 0 ] || { cat qemu.out; fail "the program under qemu exited $status"; }
[ -s teapot.ppm ] || fail "no teapot.ppm written"
"$fxr" render "$data/models/real/teapot.obj" -o host.ppm >/dev/null || fail "fxr render failed"
cmp -s teapot.ppm host.ppm || fail "the board's frame is not fxr render's ($(cmp teapot.ppm host.ppm | head -c 200))"
echo "ok: the example's frame under qemu equals fxr render's ($(stat -c %s teapot.ppm) bytes)"
