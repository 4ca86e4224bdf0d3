#!/usr/bin/env bash
# Configures and builds, once, what a cross test runs (a CTest fixture: tests/cross/CMakeLists.txt):
#   arm64, armhf   the core and fxr_frames for Arm Linux, with fxr-panel (arm64) or fxr_core_tests (armhf) (Release,
#                  FXR_WERROR=ON, FXR_HOST_PROGRAMS=OFF: no fxr CLI, no GLM, no PNG, no bench;
#                  RGB565 alone, as the panel program renders),
#                  with toolchain/aarch64-linux-gnu.cmake or arm-linux-gnueabihf.cmake
#   m3             the bodies baked by the host's fxr and the Cortex-M3 program (build_m3.sh, at -O1)
#   m0plus         the same program for the Cortex-M0+ (ARMv6-M: the core's 32-bit word forms of
#                  its wide products and divisions) at -Os, as a bare-metal build is by default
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
    # The M3 at -O1 and without the forced inlining: the frames' bits depend on neither (35 s where
    # -O3 took 142 s in the suite, and the forcing is most of what is left); bench/arm_counts.sh
    # counts the -O3 build users make. The M0+ at -Os, the bare-metal default.
    cpu=cortex-m3 build_type=Release release_flags="-O1 -DNDEBUG"
    [ "$arch" = m0plus ] && cpu=cortex-m0plus build_type=MinSizeRel release_flags=""
    # The bench's bodies, and spot with its UV grid texture: a textured frame on the CPU as on the host.
    CMAKE=$cmake FXR_FORCED_INLINE=OFF FXR_ARM_CPU=$cpu FXR_BUILD_TYPE=$build_type FXR_RELEASE_FLAGS=$release_flags FXR_BODIES="bunny teddy spot" \
        bash "$source_dir/firmware/fxr-m3/build_m3.sh" "$host_fxr" "$build" \
        >"$work/build_m3.log" 2>&1 || { cat "$work/build_m3.log"; fail "baking or building the $cpu program failed"; }
    echo "$arch: built $build/fxr-m3.elf ($cpu, $build_type)"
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
# At -O1 and without the forced inlining (FXR_FORCED_INLINE=OFF): the frames' bits depend on
# neither (integers only, UBSan-checked on the host), and the pipeline's one file
# (src/frame/target_rgb565.cpp) takes 41 s (arm64) and 52 s (armhf) at -O3 on an idle core, 18-19 s
# at -O1, less again without the forcing; bench/arm_counts.sh builds what users build.
# The preset of the architecture (CMakePresets.json: its toolchain file, Release, warnings as errors),
# with the check's own choices.
"$cmake" -S "$source_dir" --preset "$arch" -B "$build" -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DFXR_FORCED_INLINE=OFF \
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
