#!/usr/bin/env bash
# Compiles and links the firmware's libgpiod 2.x path (firmware/fxr-panel/gpio_lines_v2.cpp) against Debian 13's
# libgpiod-dev + libgpiod3, fetched by scripts/fetch-gpiod2.sh into a build-only folder, with the
# same pkg-config detection as the real build, and runs the probe. Fails, saying why, when the
# packages cannot be fetched.
# Usage: gpiod2_build_test.sh SOURCE_DIR WORK_DIR CXX_COMPILER
set -euo pipefail
source_dir=$1
work=$2
cxx=$3
deps=$source_dir/build/deps/gpiod2
if ! "$source_dir/scripts/fetch-gpiod2.sh" "$deps"; then
    echo "FAIL: Debian 13's libgpiod 2.x is not in $deps and cannot be fetched; run scripts/fetch-gpiod2.sh with network access" >&2
    exit 1
fi
triplet=$(gcc -dumpmachine)
pc_dir=$deps/root/usr/lib/$triplet/pkgconfig
[[ -f $pc_dir/libgpiod.pc ]] || { echo "FAIL: no $pc_dir/libgpiod.pc" >&2; exit 1; }
rm -rf "$work"
export PKG_CONFIG_LIBDIR=$pc_dir PKG_CONFIG_SYSROOT_DIR=$deps/root PKG_CONFIG_PATH=
cmake -S "$source_dir/tests/firmware/gpiod2_build" -B "$work" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" \
      -DFXR_FIRMWARE_DIR="$source_dir/firmware/fxr-panel" >"$work.configure.log" 2>&1 ||
    { cat "$work.configure.log" >&2; echo "FAIL: configure against libgpiod 2.x" >&2; exit 1; }
grep -q 'libgpiod 2\..*gpio_lines_v2.cpp' "$work.configure.log" ||
    { echo "FAIL: configure did not pick gpio_lines_v2.cpp" >&2; exit 1; }
cmake --build "$work" || { echo "FAIL: build against libgpiod 2.x" >&2; exit 1; }
"$work/gpiod2_probe"
