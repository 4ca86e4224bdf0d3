#!/usr/bin/env bash
# Installs, on Debian 12 as root, every package fxr's builds and tests need. Safe to re-run.
# Quick start line 1 calls it; each group says what needs it.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive

host=(
    cmake ninja-build g++                  # the build
    libgtest-dev libbenchmark-dev          # tests and the bench
    libpng-dev                             # host: PNG output
    libglm-dev                             # host: the float reference (never the core)
    libgpiod-dev                           # firmware: DC / RESET / backlight lines (libgpiod 1.6)
    clang-14 libclang-rt-14-dev            # tests: the libFuzzer build
    valgrind                               # bench: instruction counts
)
bare_metal=(
    gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-dev  # Cortex-M builds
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
    linux_arm+=(libgtest-dev:"$arch" libbenchmark-dev:"$arch" libpng-dev:"$arch" libgpiod-dev:"$arch")
done

for arch in "${linux_arm_architectures[@]}"; do
    dpkg --print-foreign-architectures | grep -qx "$arch" || dpkg --add-architecture "$arch"
done
apt-get update
apt-get install -y --no-install-recommends "${host[@]}" "${bare_metal[@]}" "${linux_arm[@]}"

# CI compiles the firmware's libgpiod 2.x path too: Debian 13's packages into build/deps/gpiod2.
"$(dirname "$0")/fetch-gpiod2.sh"
