# Cross toolchain for 64-bit Arm Linux (Raspberry Pi 3/4/5 with a 64-bit OS), Debian multiarch.
# Uses Debian 12's crossbuild-essential-arm64 (aarch64-linux-gnu-g++ 12.2) and the target's
# libraries installed as :arm64 packages (libpng-dev:arm64, libgtest-dev:arm64, libgpiod-dev:arm64,
# libbenchmark-dev:arm64; scripts/install-deps.sh, group linux_arm):
#
#   cmake -S . -B build/arm64 -G Ninja --toolchain toolchain/aarch64-linux-gnu.cmake -DCMAKE_BUILD_TYPE=Release
#
# The programs it builds run on this machine under qemu-user (CTest and gtest discovery use the
# emulator arm-linux-multiarch.cmake sets); tests/cross/ does that and checks the frames are bit-identical to x86-64.

set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(_fxr_triplet aarch64-linux-gnu)
set(_fxr_qemu qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/arm-linux-multiarch.cmake)
