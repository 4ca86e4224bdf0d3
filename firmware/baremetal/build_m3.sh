#!/usr/bin/env bash
# Bakes the bunny and the teddy with the host's `fxr bake` and builds the Cortex-M3 program with
# them (Release, FXR_WERROR=ON): BUILD_DIR/fxr-m3.elf, the baked headers in BUILD_DIR/bodies/.
# Usage: firmware/baremetal/build_m3.sh [PATH/TO/fxr] [BUILD_DIR]   (defaults build/release/fxr,
# build/m3; CMAKE: the cmake to use; FXR_ARM_CPU: cortex-m3 (default), cortex-m0plus or
# cortex-m4). Used by count_m3.sh and tests/cross/cross_build.sh.
set -euo pipefail
root=$(realpath "$(dirname "$0")/../..")
fxr=$(realpath "${1:-$root/build/release/fxr}")
build=$(realpath -m "${2:-$root/build/m3}")
cmake=${CMAKE:-cmake}
[ -x "$fxr" ] || { echo "build_m3.sh: $fxr is not an executable fxr (build the host first)" >&2; exit 1; }
command -v arm-none-eabi-g++ >/dev/null || {
    echo "build_m3.sh: arm-none-eabi-g++ not found: as root, bash $root/scripts/install-deps.sh" >&2
    exit 1
}

mkdir -p "$build/bodies"
headers=()
for entry in bunny=real/bunny.obj teddy=fer/teddy.obj; do
    name=${entry%%=*}
    "$fxr" bake "$root/tests/data/models/${entry#*=}" -o "$build/bodies/$name.h" --name "$name" >/dev/null
    headers+=("$build/bodies/$name.h")
done
header_list=$(IFS=';'; echo "${headers[*]}")
"$cmake" -S "$root/firmware/baremetal" -B "$build" -G Ninja --toolchain "$root/toolchain/arm-none-eabi-cortex-m3.cmake" \
    -DFXR_ARM_CPU="${FXR_ARM_CPU:-cortex-m3}" -DFXR_WERROR=ON -DFXR_RECORD_LINK_INPUTS=ON -DFXR_TARGET_GRAY8=OFF -DFXR_TARGET_GRAY4=OFF -DFXR_BODY_HEADERS="$header_list" >"$build/configure.log" ||
    { tail -n 30 "$build/configure.log" >&2; exit 1; }
"$cmake" --build "$build" -j2 >"$build/build.log" || { grep -E 'error|FAILED' -A5 "$build/build.log" | head -n 60 >&2; exit 1; }
