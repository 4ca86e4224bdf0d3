#!/usr/bin/env bash
# Runs what cross_build.sh built (its fixture) and checks it against the host:
#   arm64|armhf core_tests K N   shard K of N of fxr_core_tests under qemu-user
#   arm64|armhf frames HOST_FRAMES   fxr_frames under qemu-user: every line as the host's fxr_frames
#                                    writes it (the golden cases and 200 random scenes, with bands)
#   m3|m0plus frames HOST_FXR PPM_HASH   the Cortex-M3 (or M0+) program under qemu-system-arm -M
#                                    mps2-an385: each frame's hash and drawn faces as `fxr render
#                                    --preset bench`'s
#   m3 panel_symbols                 the panel drivers (fxr::panel) as the M3 build compiled them: no
#                                    heap, exception/RTTI or soft-float symbol (check_core_symbols.sh)
#   m3 divisions                     the program's calls of libgcc's 64-bit division (a library call
#                                    of ~70-150 instructions on every Cortex-M): none at all
# Usage: cross_run.sh ARCH SOURCE_DIR WORK_DIR WHAT ...
set -uo pipefail
arch=$1
source_dir=$(realpath "$2")
work=$3
what=$4
shift 4
build=$work/build
fail() { echo "FAIL: $arch $what: $*"; exit 1; }
install_hint="install them (as root) with: bash $source_dir/scripts/install-deps.sh"

if [ "$arch" = m3 ] && [ "$what" = panel_symbols ]; then
    bash "$source_dir/tests/check_core_symbols.sh" --objects "$build/fxr/firmware/drivers/panel/libfxr_panel.a" ||
        fail "fxr::panel breaks the bare-metal rules on the Cortex-M3"
    exit 0
fi

if [ "$arch" = m3 ] && [ "$what" = divisions ]; then
    command -v arm-none-eabi-objdump >/dev/null || fail "arm-none-eabi-objdump not found (binutils-arm-none-eabi); $install_hint"
    # Each function with a call to a helper: its name, once per call.
    arm-none-eabi-objdump -d -C "$build/fxr-m3.elf" >"$work/m3.dis" || fail "objdump of fxr-m3.elf failed"
    # The division helpers of firmware/boards/cortex-m/wide_helpers.txt, as one alternation.
    division_helpers=$(awk '$2 == "division" { printf "%s%s", (n++ ? "|" : ""), $1 }' "$source_dir/firmware/boards/cortex-m/wide_helpers.txt")
    awk -v helpers="$division_helpers" '/^[0-9a-f]+ <.*>:$/ { fn = $0; sub(/^[0-9a-f]+ </, "", fn); sub(/\(.*$/, "", fn) }
         $0 ~ ("\tbl\t.*<(" helpers ")>") { print fn }' \
        "$work/m3.dis" | grep -v '^__' | sort | uniq -c >"$work/callers"
    # The same reading finds the program's other calls (memset, the core's out-of-line functions):
    # were it to find none, it would be reading the disassembly wrong, not proving anything.
    calls=$(grep -c $'\tbl\t' "$work/m3.dis")
    [ "$calls" -gt 100 ] || fail "only $calls calls found in the disassembly: the check reads it wrong"
    [ ! -s "$work/callers" ] || fail "64-bit division called from: $(cat "$work/callers")"
    echo "cortex-m3: no call of a 64-bit division helper among the program's $calls calls"
    exit 0
fi

if [ "$arch" = m3 ] || [ "$arch" = m0plus ]; then
    host_fxr=$(realpath "$1")
    ppm_hash=$(realpath "$2")
    command -v qemu-system-arm >/dev/null || fail "qemu-system-arm not found (qemu-system-arm); $install_hint"
    bash "$source_dir/firmware/fxr-m3/run_m3.sh" "$build/fxr-m3.elf" >"$work/m3.log" 2>"$work/qemu.log"
    status=$?
    [ "$status" -eq 0 ] || { cat "$work/m3.log" "$work/qemu.log"; fail "the $arch program exited with status $status (124: timeout)"; }
    checked=0
    textured=$source_dir/tests/data/models/textured
    for entry in bunny=real/bunny.obj teddy=fer/teddy.obj spot=textured/spot.obj; do
        name=${entry%%=*}
        modes="wire flat gouraud phong" texture=()
        if [ "$name" = spot ]; then modes="$modes unlit bilinear" texture=(--texture "$textured/spot_grid.png"); fi
        for mode in $modes; do
            case $mode in
                unlit) mode_args=(--mode gouraud --textures unlit) ;;
                bilinear) mode_args=(--mode gouraud --sampling bilinear) ;;
                *) mode_args=(--mode "$mode") ;;
            esac
            "$host_fxr" render "$source_dir/tests/data/models/${entry#*=}" "${texture[@]}" --preset bench "${mode_args[@]}" \
                -o "$work/host.ppm" >"$work/out" 2>"$work/err" || fail "host fxr render failed: $(cat "$work/err")"
            host_hash=$("$ppm_hash" "$work/host.ppm") || fail "fxr_ppm_hash $work/host.ppm failed"
            host_drawn=$(sed -nE 's/.* ([0-9]+) drawn$/\1/p' "$work/out")
            expected="$name $mode $host_hash drawn $host_drawn"
            actual=$(grep -E "^$name $mode " "$work/m3.log")
            [ "$actual" = "$expected" ] || fail "$name $mode: the $arch printed '$actual', the host's frame is '$expected'"
            checked=$((checked + 1))
        done
    done
    [ "$(wc -l <"$work/m3.log")" -eq "$checked" ] || { cat "$work/m3.log"; fail "the $arch printed more than the $checked frames"; }
    echo "$arch: $checked frames bit-identical to the host's (bench scene, bunny, teddy and the textured spot, each mode, unlit and bilinear)"
    exit 0
fi

case $arch in
    arm64) triplet=aarch64-linux-gnu qemu=qemu-aarch64 ;;
    armhf) triplet=arm-linux-gnueabihf qemu=qemu-arm ;;
    *) fail "unknown architecture '$arch'" ;;
esac
command -v "$qemu" >/dev/null || fail "$qemu not found (qemu-user); $install_hint"
run_arm() { "$qemu" -L "/usr/$triplet" "$@"; }
case $what in
    core_tests)
        shard=$1 shards=$2
        # Power.AccuracyOverTheWholeRangeEveryN measures the integer power against long double, which
        # is quad precision in software on aarch64 (33 s under qemu): the integer code is the host's,
        # and the frames that use it are compared below.
        GTEST_SHARD_INDEX=$shard GTEST_TOTAL_SHARDS=$shards run_arm "$build/tests/fxr_core_tests" \
            --gtest_filter=-Power.AccuracyOverTheWholeRangeEveryN \
            >"$work/core_tests_$shard.log" 2>&1 ||
            { grep -E '^\[  FAILED  \]|Failure' -A8 "$work/core_tests_$shard.log" | head -n 60; fail "fxr_core_tests shard $shard failed"; }
        echo "$arch: fxr_core_tests shard $shard of $shards: $(grep -E '^\[  PASSED  \]' "$work/core_tests_$shard.log")"
        ;;
    frames)
        host_frames=$(realpath "$1")
        models=$source_dir/tests/data/models cases=$source_dir/tests/golden/cases.txt
        "$host_frames" "$models" "$cases" 200 >"$work/frames.host" || fail "the host's fxr_frames failed"
        run_arm "$build/tests/fxr_frames" "$models" "$cases" 200 >"$work/frames.arm" || fail "fxr_frames failed under $qemu"
        diff "$work/frames.host" "$work/frames.arm" >"$work/frames.diff" ||
            { head -n 20 "$work/frames.diff"; fail "frames differ from the host's (diff: $work/frames.diff)"; }
        echo "$arch: $(wc -l <"$work/frames.arm") frames (golden cases, random scenes, and their bands) bit-identical to the host's"
        ;;
    *) fail "unknown check '$what'" ;;
esac
