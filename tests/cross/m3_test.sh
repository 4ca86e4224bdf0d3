#!/usr/bin/env bash
# The Cortex-M3 program renders bit-identical frames to the host: bakes the bunny and teddy with the
# host's `fxr bake`, builds firmware/baremetal for the FPU-less Cortex-M3 (FXR_WERROR=ON), runs it
# under qemu-system-arm -M mps2-an385 with semihosting, and checks that each frame's hash (bench
# scene, each mode) equals the hash of `fxr render --preset bench` on the host, and so do the
# drawn-face counts.
# Usage: m3_test.sh SOURCE_DIR WORK_DIR HOST_FXR PPM_HASH   (CMAKE: the cmake to use)
# A missing toolchain or qemu makes the test fail, saying what to install.
set -uo pipefail
source_dir=$(realpath "$1")
work=$2
host_fxr=$(realpath "$3")
ppm_hash=$(realpath "$4")
cmake=${CMAKE:-cmake}
fail() { echo "FAIL: cortex-m3: $*"; exit 1; }

install_hint="install them (as root) with: bash $source_dir/scripts/install-deps.sh"
command -v arm-none-eabi-g++ >/dev/null ||
    fail "arm-none-eabi-g++ not found (gcc-arm-none-eabi, libnewlib-arm-none-eabi, libstdc++-arm-none-eabi-dev); $install_hint"
command -v qemu-system-arm >/dev/null || fail "qemu-system-arm not found (qemu-system-arm); $install_hint"

mkdir -p "$work" || fail "cannot create $work"
build=$work/build
bash "$source_dir/firmware/baremetal/build_m3.sh" "$host_fxr" "$build" >"$work/build_m3.log" 2>&1 ||
    { cat "$work/build_m3.log"; fail "baking or building the M3 program failed"; }

bash "$source_dir/firmware/baremetal/run_m3.sh" "$build/fxr-m3.elf" >"$work/m3.log" 2>"$work/qemu.log"
status=$?
[ "$status" -eq 0 ] || { cat "$work/m3.log" "$work/qemu.log"; fail "the M3 program exited with status $status (124: timeout)"; }

checked=0
for entry in bunny=real/bunny.obj teddy=fer/teddy.obj; do
    name=${entry%%=*}
    for mode in wire flat gouraud; do
        "$host_fxr" render "$source_dir/tests/data/models/${entry#*=}" --preset bench --mode "$mode" \
            -o "$work/host.ppm" >"$work/out" 2>"$work/err" || fail "host fxr render failed: $(cat "$work/err")"
        host_hash=$("$ppm_hash" "$work/host.ppm") || fail "fxr_ppm_hash $work/host.ppm failed"
        host_drawn=$(sed -nE 's/.* ([0-9]+) drawn$/\1/p' "$work/out")
        expected="$name $mode $host_hash drawn $host_drawn"
        actual=$(grep -E "^$name $mode " "$work/m3.log")
        [ "$actual" = "$expected" ] || fail "$name $mode: the M3 printed '$actual', the host's frame is '$expected'"
        checked=$((checked + 1))
    done
done
[ "$(wc -l <"$work/m3.log")" -eq "$checked" ] || { cat "$work/m3.log"; fail "the M3 printed more than the $checked frames"; }
echo "cortex-m3: $checked frames bit-identical to the host's (bench scene, bunny and teddy, each mode)"
