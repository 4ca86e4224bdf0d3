#!/usr/bin/env bash
# Configures and builds, once, what a cross test runs (a CTest fixture: tests/cross/CMakeLists.txt):
#   arm64, armhf   the core and fxr_frames for Arm Linux, with fxr-panel (arm64) or fxr_core_tests (armhf) (Release,
#                  FXR_WERROR=ON, FXR_HOST_PROGRAMS=OFF: no fxr CLI, no GLM, no PNG, no bench;
#                  RGB565 alone, as the panel program renders),
#                  with toolchain/aarch64-linux-gnu.cmake or arm-linux-gnueabihf.cmake
#   m3             the bodies baked by the host's fxr and the Cortex-M3 program (build_m3.sh, at -Og)
#   m0plus         one build for the Cortex-M0+ (ARMv6-M: the core's 32-bit word forms of its
#                  wide products and divisions) at -Os, as a bare-metal build is by default: the
#                  top level's preset m0plus (the core with its three targets, the panel drivers,
#                  examples/bare_metal*) with the boards and the bench's bodies, so the M3
#                  program too (firmware/fxr-m3/fxr_m3_program.cmake); core_integer_rule_cortex_m0plus
#                  checks its libraries, example_bare_metal_qemu and cross_m0plus_frames run it
# Usage: cross_build.sh arm64|armhf|m3|m0plus SOURCE_DIR WORK_DIR [HOST_FXR]   (CMAKE: the cmake to use)
# A missing cross compiler, qemu or :ARCH library fails, saying what to install.
set -uo pipefail
arch=$1
source_dir=$(realpath "$2")
work=$3
cmake=${CMAKE:-cmake}
fail() { echo "FAIL: $arch: $*"; exit 1; }
install_hint="install them (as root) with: bash $source_dir/scripts/install-deps.sh"
mkdir -p "$work" || fail "cannot create $work"
build=$work/build

if [ "$arch" = m3 ] || [ "$arch" = m0plus ]; then
    host_fxr=$(realpath "$4")
    command -v arm-none-eabi-g++ >/dev/null ||
        fail "arm-none-eabi-g++ not found (gcc-arm-none-eabi, libnewlib-arm-none-eabi, libstdc++-arm-none-eabi-dev); $install_hint"
    # The bench's bodies, and spot with its UV grid texture: a textured frame on the CPU as on the host.
    bodies="bunny teddy spot"
    if [ "$arch" = m0plus ]; then
        # Without the forced inlining: a float operation in any function the pipeline reaches stays
        # a helper call even where forcing it inline would have folded it away, so the integer
        # rule's check is the stricter for it; the frames' bits do not depend on it.
        headers=$(CMAKE=$cmake FXR_BAKE_ONLY=1 FXR_BODIES=$bodies bash "$source_dir/firmware/fxr-m3/build_m3.sh" \
                  "$host_fxr" "$build" 2>"$work/bake.log") || { cat "$work/bake.log"; fail "baking the bodies failed"; }
        unset CFLAGS CXXFLAGS CPPFLAGS LDFLAGS  # the target's flags come from the toolchain file alone
        "$cmake" -S "$source_dir" --preset m0plus -B "$build" -DFXR_FORCED_INLINE=OFF -DFXR_WERROR=ON \
            -DFXR_RECORD_LINK_INPUTS=ON -DFXR_BOARDS=ON -DFXR_BODY_HEADERS="$headers" >"$work/configure.log" 2>&1 ||
            { tail -n 30 "$work/configure.log"; fail "configure failed (log: $work/configure.log)"; }
        "$cmake" --build "$build" -j2 >"$work/build.log" 2>&1 ||
            { grep -E 'error|FAILED' -A5 "$work/build.log" | head -n 60; fail "build failed (log: $work/build.log)"; }
        [ -f "$build/fxr-m3.elf" ] || fail "no fxr-m3.elf was linked"
        echo "m0plus: built the core, the panel drivers, the bare-metal examples and $build/fxr-m3.elf"
        exit 0
    fi
    # The M3 at -Og and without the forced inlining: the frames' bits depend on neither (the
    # pipeline's file 29 s at -O1, about 12 s at -Og, where -O3 took 142 s in the suite);
    # bench/arm_counts.sh counts the -O3 build users make.
    CMAKE=$cmake FXR_FORCED_INLINE=OFF FXR_ARM_CPU=cortex-m3 FXR_RELEASE_FLAGS="-Og -DNDEBUG" FXR_BODIES=$bodies \
        bash "$source_dir/firmware/fxr-m3/build_m3.sh" "$host_fxr" "$build" \
        >"$work/build_m3.log" 2>&1 || { cat "$work/build_m3.log"; fail "baking or building the cortex-m3 program failed"; }
    echo "m3: built $build/fxr-m3.elf (cortex-m3)"
    exit 0
fi

case $arch in
    arm64) triplet=aarch64-linux-gnu ;;
    armhf) triplet=arm-linux-gnueabihf ;;
    *) fail "unknown architecture '$arch' (arm64, armhf, m3 or m0plus)" ;;
esac
command -v "$triplet-g++" >/dev/null || fail "$triplet-g++ not found (crossbuild-essential-$arch); $install_hint"
for lib in libgtest.a libgpiod.so; do
    [ -e "/usr/lib/$triplet/$lib" ] || fail "/usr/lib/$triplet/$lib missing (the :$arch -dev packages); $install_hint"
done
# At -Og and without the forced inlining (FXR_FORCED_INLINE=OFF): the frames' bits depend on
# neither (integers only, UBSan-checked on the host), and the pipeline's one file
# (src/frame/target_rgb565.cpp) takes 41 s (arm64) and 52 s (armhf) at -O3 on an idle core, 14 s at
# -O1 without the forcing, 5.6 s at -Og (arm64); bench/arm_counts.sh builds what users build.
# The preset of the architecture (CMakePresets.json: its toolchain file, Release, warnings as errors),
# with the check's own choices.
"$cmake" -S "$source_dir" --preset "$arch" -B "$build" -DCMAKE_CXX_FLAGS_RELEASE="-Og -DNDEBUG" -DFXR_FORCED_INLINE=OFF \
    -DFXR_HOST_PROGRAMS=OFF -DFXR_TARGET_GRAY8=OFF -DFXR_TARGET_GRAY4=OFF -DFXR_RECORD_LINK_INPUTS=ON \
    >"$work/configure.log" 2>&1 || { tail -n 30 "$work/configure.log"; fail "configure failed (log: $work/configure.log)"; }
# The unit tests on armhf alone: the 32-bit CPU is where the core's 32-bit word forms run; arm64 (a
# 64-bit CPU as the host is) checks the frames and builds the board program, sparing the suite a
# build of the tests.
targets=(fxr_frames fxr-panel)
[ "$arch" = armhf ] && targets=(fxr_core_tests fxr_frames)  # fxr-panel's compile: arm64's
"$cmake" --build "$build" -j2 --target "${targets[@]}" >"$work/build.log" 2>&1 ||
    { grep -E 'error|FAILED' -A5 "$work/build.log" | head -n 60; fail "build failed (log: $work/build.log)"; }
for target in "${targets[@]}"; do
    path=$(find "$build" -name "$target" -type f -perm -u+x | head -n 1)
    machine=$(readelf -h "$path" | sed -nE 's/^ *Machine: *//p')
    case $machine in AArch64 | ARM) ;; *) fail "$path is not an Arm executable (machine: $machine)" ;; esac
done
echo "$arch: built ${targets[*]}"
