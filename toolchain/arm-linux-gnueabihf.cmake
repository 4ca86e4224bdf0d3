# Cross toolchain for 32-bit Arm Linux with hardware float (Raspberry Pi 2 and later with a 32-bit
# OS; Debian's armhf is ARMv7-A, Thumb-2, VFPv3-D16), Debian multiarch.
# Uses Debian 12's crossbuild-essential-armhf (arm-linux-gnueabihf-g++ 12.2) and the target's
# libraries installed as :armhf packages (libpng-dev:armhf, libgtest-dev:armhf, libgpiod-dev:armhf,
# libbenchmark-dev:armhf; scripts/install-deps.sh, group linux_arm):
#
#   cmake -S . -B build/armhf -G Ninja --toolchain toolchain/arm-linux-gnueabihf.cmake -DCMAKE_BUILD_TYPE=Release
#
# The programs it builds run on this machine under qemu-user (CTest and gtest discovery use the
# emulator arm-linux-multiarch.cmake sets); tests/cross/ does that and checks the frames are bit-identical to x86-64.

set(CMAKE_SYSTEM_PROCESSOR arm)
set(_fxr_triplet arm-linux-gnueabihf)
set(_fxr_qemu qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/arm-linux-multiarch.cmake)
