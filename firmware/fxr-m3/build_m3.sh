#!/usr/bin/env bash
# Bakes bodies with the host's `fxr bake` (and, for the float twin, bench's fxr_bake_twin) and
# builds the Cortex-M programs with them (Release unless FXR_BUILD_TYPE, FXR_WERROR=ON): BUILD_DIR/fxr-m3.elf (the core)
# and BUILD_DIR/fxr-twin.elf (the twin), the baked headers in BUILD_DIR/bodies/. A header is
# replaced only when its text changes, so a second build with the same bodies compiles nothing.
# Usage: firmware/fxr-m3/build_m3.sh [PATH/TO/fxr] [BUILD_DIR]   (defaults build/release/fxr,
# build/m3). Environment:
#   FXR_BODIES         bodies to bake, of kocka teddy bunny cow frog spot spot_plain (default
#                      "bunny teddy"; spot: Keenan Crane's cow with a UV grid texture, nearest or bilinear)
#   FXR_PROGRAMS       what to build: fxr-m3 and/or fxr-twin (default fxr-m3)
#   FXR_TWIN_BAKER     bench's fxr_bake_twin, for fxr-twin (default: beside fxr, bench/fxr_bake_twin)
#   FXR_ARM_CPU        cortex-m3 (default), cortex-m0plus or cortex-m4
#   FXR_ARM_FLOAT_ABI  soft (default), or hard (cortex-m4 with its FPU; fxr-twin only)
#   FXR_BUILD_TYPE     Release (default: -O3, what the counts measure) or MinSizeRel (-Os)
#   FXR_RELEASE_FLAGS  Release's flags instead of -O3 -DNDEBUG (the suite's frames check: -Og)
#   FXR_FORCED_INLINE  ON (default, what the counts measure) or OFF (the suite's frames check)
#   CMAKE              the cmake to use
#   FXR_BAKE_ONLY      1: bake the core's bodies into BUILD_DIR/bodies/core and stop, their paths
#                      on stdout separated by ';' (the suite's M0+ build: tests/cross/cross_build.sh)
# Used by bench/arm_counts.sh and tests/cross/cross_build.sh.
set -euo pipefail
root=$(realpath "$(dirname "$0")/../..")
fxr=$(realpath "${1:-$root/build/release/fxr}")
build=$(realpath -m "${2:-$root/build/m3}")
cmake=${CMAKE:-cmake}
programs=${FXR_PROGRAMS:-fxr-m3}
[ -x "$fxr" ] || { echo "build_m3.sh: $fxr is not an executable fxr (build the host first)" >&2; exit 1; }
command -v arm-none-eabi-g++ >/dev/null || {
    echo "build_m3.sh: arm-none-eabi-g++ not found: as root, bash $root/scripts/install-deps.sh" >&2
    exit 1
}
twin=false
for program in $programs; do
    case $program in
        fxr-m3) ;;
        fxr-twin) twin=true ;;
        *) echo "build_m3.sh: FXR_PROGRAMS: unknown program '$program' (fxr-m3, fxr-twin)" >&2; exit 2 ;;
    esac
done
baker=${FXR_TWIN_BAKER:-$(dirname "$fxr")/bench/fxr_bake_twin}
if $twin && [ ! -x "$baker" ]; then
    echo "build_m3.sh: $baker is not bench's fxr_bake_twin (cmake --build build/release --target fxr_bake_twin)" >&2
    exit 1
fi

# Runs a baking command that writes HEADER.new, then keeps the old HEADER when the text is the same.
bake() {
    local header=$1
    shift
    "$@" >/dev/null
    if cmp -s "$header.new" "$header"; then rm -f "$header.new"; else mv -f "$header.new" "$header"; fi
}
mkdir -p "$build/bodies/core" "$build/bodies/twin"
core_headers=() twin_headers=()
for name in ${FXR_BODIES:-bunny teddy}; do
    texture=() core_options=()
    case $name in
        kocka | teddy | frog) model=$root/tests/data/models/fer/$name.obj ;;
        bunny | cow) model=$root/tests/data/models/real/$name.obj ;;
        spot)
            # Textured: a 256x256 UV grid on Keenan Crane's cow, sampled nearest (the programs' "bilinear"
            # frames sample it bilinear).
            model=$root/tests/data/models/textured/spot.obj
            texture=(--texture "$root/tests/data/models/textured/spot_grid.png") ;;
        spot_plain)
            # spot's faces without the texture: what texturing adds to a pixel, beside spot.
            model=$root/tests/data/models/textured/spot.obj
            core_options=(--textures off) ;;
        *) echo "build_m3.sh: FXR_BODIES: unknown body '$name' (kocka teddy bunny cow frog spot spot_plain)" >&2; exit 2 ;;
    esac
    # As the bench scene (`fxr render --preset bench`) prepares them: open parts one-sided.
    header=$build/bodies/core/$name.h
    bake "$header" "$fxr" bake "$model" -o "$header.new" --name "$name" --open one-sided "${texture[@]}" "${core_options[@]}"
    core_headers+=("$header")
    if $twin; then
        header=$build/bodies/twin/$name.h
        bake "$header" "$baker" "$model" "$header.new" "$name" "${texture[@]}"
        twin_headers+=("$header")
    fi
done
joined() { local IFS=';'; echo "$*"; }
if [ "${FXR_BAKE_ONLY:-}" = 1 ]; then
    joined "${core_headers[@]}"
    exit 0
fi
# The CPU's preset (firmware/fxr-m3/CMakePresets.json: the toolchain file, the CPU and its
# float ABI, Release, RGB565 alone), with the caller's choices and the bodies.
case ${FXR_ARM_CPU:-cortex-m3}/${FXR_ARM_FLOAT_ABI:-soft} in
    cortex-m0plus/soft) preset=m0plus ;;
    cortex-m3/soft) preset=m3 ;;
    cortex-m4/soft) preset=m4 ;;
    cortex-m4/hard) preset=m4f ;;
    *) echo "build_m3.sh: no preset for FXR_ARM_CPU=${FXR_ARM_CPU:-} FXR_ARM_FLOAT_ABI=${FXR_ARM_FLOAT_ABI:-soft}" >&2; exit 2 ;;
esac
"$cmake" -S "$root/firmware/fxr-m3" --preset "$preset" -B "$build" \
    -DCMAKE_BUILD_TYPE="${FXR_BUILD_TYPE:-Release}" ${FXR_RELEASE_FLAGS:+"-DCMAKE_CXX_FLAGS_RELEASE=$FXR_RELEASE_FLAGS"} -DFXR_FORCED_INLINE="${FXR_FORCED_INLINE:-ON}" \
    -DFXR_RECORD_LINK_INPUTS=ON -DFXR_BODY_HEADERS="$(joined "${core_headers[@]}")" \
    -DFXR_TWIN_HEADERS="$(joined "${twin_headers[@]}")" >"$build/configure.log" ||
    { tail -n 30 "$build/configure.log" >&2; exit 1; }
# fxr_panel too: the panel drivers as this build compiles them, which cross_m3_panel_symbols checks.
# shellcheck disable=SC2086 # one word per program
"$cmake" --build "$build" -j2 --target $programs fxr_panel >"$build/build.log" ||
    { grep -E 'error|FAILED' -A5 "$build/build.log" | head -n 60 >&2; exit 1; }
