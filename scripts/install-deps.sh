#!/usr/bin/env bash
# Installs, on Debian 12 as root, every package fxr's builds and tests need, and nothing is assumed
# to be there already beyond Debian's required packages and apt. Safe to re-run. Quick start line 1
# calls it; each group says what needs it.
#
#   scripts/install-deps.sh           install (apt-get), then fetch Debian 13's libgpiod 2 (build/deps)
#   scripts/install-deps.sh --list    print the packages it installs, one per line, and nothing else
#
# The test `deps_named` (tests/deps/) checks, after every build of the suite, that each header,
# library and program the builds and tests used belongs to a package named here or to one these
# depend on: a package installed by hand fails it on the machine that forgot to name it.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive

host=(
    cmake ninja-build g++ pkg-config       # the build (pkg-config: libgpiod for firmware/)
    dpkg-dev                               # cpack -G DEB: dpkg-shlibdeps finds the package's Depends
    libgtest-dev libbenchmark-dev          # tests and the bench
    libpng-dev                             # host: PNG output
    libgif-dev                             # host: fxr render --turntable's animated GIF (giflib)
    libsdl2-dev                            # host: fxr view, fxr-panel --show-glass (left out without it)
    libx11-dev                             # host: a window another client destroys is closed (Xlib error handler)
    xvfb xdotool x11-apps                  # tests: those windows under a virtual X server, mouse and keys, xwd
    python3-pil                            # tests: Pillow decodes the GIFs and images they compare
    libglm-dev                             # host: the float reference (never the core)
    libosmesa6-dev libglu1-mesa-dev        # host: fxr compare --reference opengl (OSMesa, GLU; left out without them)
    nlohmann-json3-dev                     # host: the JSON of fxr compare and fxr info --json
    libgpiod-dev                           # firmware: DC / RESET / backlight lines (libgpiod 1.6)
    clang-14 libclang-rt-14-dev            # tests: the libFuzzer build
    clang-format-14                        # tests: the C++ sources as .clang-format writes them (format)
    valgrind                               # bench: instruction counts
    libtinyobjloader-dev                   # bench: fxr_prepare_bench measures the preparation against it
    debian-archive-keyring                 # scripts/fetch-gpiod2.sh: trixie's keys (2023.3+deb12u2 on)
    mmdebstrap                             # scripts/clean-root-check.sh: the Quick start in a fresh root
)
# Cortex-M builds: the compiler, newlib's C library and libstdc++'s headers (the bare-metal programs
# link no C++ runtime, so libstdc++-arm-none-eabi-newlib, the 1.5 GB library package, is not needed).
bare_metal=(
    gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-dev
    qemu-system-arm                        # tests: the Cortex-M3 run (mps2-an385, semihosting)
)
# Cross builds for Raspberry Pi class boards (toolchain/aarch64-linux-gnu.cmake,
# toolchain/arm-linux-gnueabihf.cmake): Debian multiarch, so the target's libraries are the same
# packages for arm64 / armhf, installed beside the host's.
linux_arm_architectures=(arm64 armhf)
linux_arm=(
    crossbuild-essential-arm64 crossbuild-essential-armhf  # the cross compilers
    qemu-user                              # tests: the ARM builds run under qemu-aarch64 / qemu-arm
)
for arch in "${linux_arm_architectures[@]}"; do
    linux_arm+=(libgtest-dev:"$arch" libbenchmark-dev:"$arch" libpng-dev:"$arch" libgpiod-dev:"$arch" libgif-dev:"$arch")
done

if [ "${1:-}" = "--list" ]; then
    printf '%s\n' "${host[@]}" "${bare_metal[@]}" "${linux_arm[@]}"
    exit 0
fi
[ $# -eq 0 ] || { echo "usage: $0 [--list]" >&2; exit 2; }

for arch in "${linux_arm_architectures[@]}"; do
    dpkg --print-foreign-architectures | grep -qx "$arch" || dpkg --add-architecture "$arch"
done
apt-get update
apt-get install -y --no-install-recommends "${host[@]}" "${bare_metal[@]}" "${linux_arm[@]}"

# CI compiles the firmware's libgpiod 2.x path too: Debian 13's packages into build/deps/gpiod2.
"$(dirname "$0")/fetch-gpiod2.sh"
