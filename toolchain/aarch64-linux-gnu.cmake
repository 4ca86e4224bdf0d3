# Cross toolchain for 64-bit Arm Linux (Raspberry Pi 3/4/5 with a 64-bit OS), Debian multiarch.
# Uses Debian 12's crossbuild-essential-arm64 (aarch64-linux-gnu-g++ 12.2) and the target's
# libraries installed as :arm64 packages (libpng-dev:arm64, libgtest-dev:arm64, libgpiod-dev:arm64,
# libbenchmark-dev:arm64; scripts/install-deps.sh, group linux_arm):
#
#   cmake -S . -B build/arm64 -G Ninja --toolchain toolchain/aarch64-linux-gnu.cmake -DCMAKE_BUILD_TYPE=Release
#
# The programs it builds run on this machine under qemu-user (CTest and gtest discovery use the
# emulator below); tests/cross/ does that and checks the frames are bit-identical to x86-64.

set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(_fxr_triplet aarch64-linux-gnu)

set(CMAKE_C_COMPILER ${_fxr_triplet}-gcc)
set(CMAKE_CXX_COMPILER ${_fxr_triplet}-g++)

# Multiarch, not a sysroot: the target's libraries live in /usr/lib/aarch64-linux-gnu beside the
# host's, its headers in /usr/include (shared) and /usr/include/aarch64-linux-gnu. Debian's cross
# compiler searches both by itself; this tells CMake's find_library/find_package to look in the
# aarch64 directory (and so never in /usr/lib/x86_64-linux-gnu).
set(CMAKE_LIBRARY_ARCHITECTURE ${_fxr_triplet})

# pkg-config (libgpiod for firmware/) must read the target's .pc files only, never the host's.
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/${_fxr_triplet}/pkgconfig:/usr/share/pkgconfig)
unset(ENV{PKG_CONFIG_PATH})

# -Wno-psabi: silences GCC's notes that passing std::span<int64> (and such) changed ABI in GCC 7.1
# (irrelevant: everything is built with this compiler).
set(CMAKE_CXX_FLAGS_INIT "-Wno-psabi")

# Run target programs (tests, gtest discovery) with the cross libc's dynamic loader.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /usr/${_fxr_triplet})

# Build tools come from the host.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
