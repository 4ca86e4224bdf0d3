#!/usr/bin/env bash
# The size of examples/bare_metal on a Cortex-M0+ and a Cortex-M3: code (.text) and constants
# (.rodata, of which the baked teapot is 45,008 bytes) and RAM (.bss), everything on against a
# Gouraud-only core (one light, one channel, RGB565, no textures), at -Os (MinSizeRel, the bare-metal default)
# and -O3 (Release). Prints a Markdown table; takes a few minutes (eight builds).
# Usage: examples/bare_metal/size_table.sh [WORK_DIR]   (default build/size)
set -euo pipefail
root=$(realpath "$(dirname "$0")/../..")
work=$(realpath -m "${1:-$root/build/size}")
gouraud_only=(-DFXR_WITH_WIRE=OFF -DFXR_WITH_FLAT=OFF -DFXR_WITH_PHONG=OFF -DFXR_WITH_PERSPECTIVE=OFF -DFXR_WITH_RGB=OFF
              -DFXR_WITH_SPECULAR=OFF -DFXR_WITH_DISTANCE=OFF -DFXR_WITH_TEXTURES=OFF -DFXR_MAX_LIGHTS=1)
echo "| CPU | build | core | .text (code) | .rodata (constants) | .bss (RAM) |"
echo "|---|---|---|---|---|---|"
for cpu in m0plus m3; do
    for type in MinSizeRel Release; do
        for config in everything gouraud; do
            dir=$work/$cpu-$type-$config
            args=(-DCMAKE_BUILD_TYPE="$type" -DFXR_TARGET_GRAY8=OFF -DFXR_TARGET_GRAY4=OFF)
            [ "$config" = gouraud ] && args+=("${gouraud_only[@]}")
            cmake -S "$root" -B "$dir" -G Ninja --toolchain "$root/toolchain/arm-none-eabi-cortex-$cpu.cmake" "${args[@]}" >/dev/null
            cmake --build "$dir" --target fxr_bare_metal >/dev/null
            arm-none-eabi-size -A "$dir/examples/bare_metal/fxr_bare_metal.elf" |
                awk -v cpu="${cpu/m0plus/M0+}" -v type="$type" -v config="$config" '
                    $1 == ".text" { text = $2 } $1 == ".rodata" { rodata = $2 } $1 == ".bss" { bss = $2 }
                    END { printf "| %s | %s | %s | %d | %d | %d |\n", "Cortex-" toupper(cpu), type,
                          config == "gouraud" ? "Gouraud only" : "everything on", text, rodata, bss }'
        done
    done
done
