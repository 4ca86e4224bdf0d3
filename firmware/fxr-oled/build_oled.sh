#!/usr/bin/env bash
# Bakes the teddy, the cube (kocka) and the textured numbered cube (dice) with the host's `fxr bake` and builds the LM3S6965 program
# with them (Release, FXR_WERROR=ON), each without its shared edges (`--edges off`: the program draws
# no wireframe, and the teddy's would be 38 KB of flash): BUILD_DIR/fxr-oled.elf, its map BUILD_DIR/fxr-oled.map, the
# baked headers in BUILD_DIR/bodies/.
# Usage: firmware/fxr-oled/build_oled.sh [PATH/TO/fxr] [BUILD_DIR]   (defaults build/release/fxr,
# build/oled; CMAKE: the cmake to use; FXR_OLED_BAND_ROWS: rows per band, default 32;
# FXR_RELEASE_FLAGS: Release's flags instead of -O3 -DNDEBUG; FXR_FORCED_INLINE: ON, the default,
# or OFF). Used by the oled_build test fixture (at -Og without the forced inlining: the frames'
# bits depend on neither) and count_oled.sh (the -O3 build a user makes).
set -euo pipefail
root=$(realpath "$(dirname "$0")/../..")
fxr=$(realpath "${1:-$root/build/release/fxr}")
build=$(realpath -m "${2:-$root/build/oled}")
cmake=${CMAKE:-cmake}
[ -x "$fxr" ] || { echo "build_oled.sh: $fxr is not an executable fxr (build the host first)" >&2; exit 1; }
command -v arm-none-eabi-g++ >/dev/null || {
    echo "build_oled.sh: arm-none-eabi-g++ not found: as root, bash $root/scripts/install-deps.sh" >&2
    exit 1
}

mkdir -p "$build/bodies"
headers=()
for name in teddy kocka; do
    "$fxr" bake "$root/tests/data/models/fer/$name.obj" -o "$build/bodies/$name.h" --name "$name" --edges off >/dev/null
    headers+=("$build/bodies/$name.h")
done
# The textured cube: the numbered cube, its 192x128 texture resampled to 48x32 (3 KB of flash).
"$fxr" bake "$root/tests/data/models/textured/numbered_cube.obj" -o "$build/bodies/dice.h" --name dice --texture-size 48 --edges off >/dev/null
headers+=("$build/bodies/dice.h")
header_list=$(IFS=';'; echo "${headers[*]}")
# The preset lm3s6965 (firmware/fxr-oled/CMakePresets.json: the M3 toolchain file, warnings as
# errors), with the bodies and the band height.
"$cmake" -S "$root/firmware/fxr-oled" --preset lm3s6965 -B "$build" \
    ${FXR_RELEASE_FLAGS:+"-DCMAKE_CXX_FLAGS_RELEASE=$FXR_RELEASE_FLAGS"} -DFXR_FORCED_INLINE="${FXR_FORCED_INLINE:-ON}" \
    -DFXR_RECORD_LINK_INPUTS=ON -DFXR_OLED_BAND_ROWS="${FXR_OLED_BAND_ROWS:-32}" -DFXR_BODY_HEADERS="$header_list" >"$build/configure.log" ||
    { tail -n 30 "$build/configure.log" >&2; exit 1; }
"$cmake" --build "$build" -j2 >"$build/build.log" || { grep -E 'error|FAILED' -A5 "$build/build.log" | head -n 60 >&2; exit 1; }
