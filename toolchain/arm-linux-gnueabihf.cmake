# Cross toolchain for 32-bit Arm Linux with hardware float (Raspberry Pi 2 and later with a 32-bit
# OS; Debian's armhf is ARMv7-A, Thumb-2, VFPv3-D16), Debian multiarch.
# Uses Debian 12's crossbuild-essential-armhf (arm-linux-gnueabihf-g++ 12.2) and the target's
# libraries installed as :armhf packages (libpng-dev:armhf, libgtest-dev:armhf, libgpiod-dev:armhf,
# libbenchmark-dev:armhf; scripts/install-deps.sh, group linux_arm):
#
#   cmake -S . -B build/armhf -G Ninja --toolchain toolchain/arm-linux-gnueabihf.cmake -DCMAKE_BUILD_TYPE=Release
#
# The programs it builds run on this machine under qemu-user (CTest and gtest discovery use the
# emulator below); tests/cross/ does that and checks the frames are bit-identical to x86-64.

set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(_fxr_triplet arm-linux-gnueabihf)

set(CMAKE_C_COMPILER ${_fxr_triplet}-gcc)
set(CMAKE_CXX_COMPILER ${_fxr_triplet}-g++)

# Multiarch, not a sysroot: the target's libraries live in /usr/lib/arm-linux-gnueabihf beside the
# host's, its headers in /usr/include (shared) and /usr/include/arm-linux-gnueabihf. Debian's cross
# compiler searches both by itself; this tells CMake's find_library/find_package to look in the
# armhf directory (and so never in /usr/lib/x86_64-linux-gnu).
set(CMAKE_LIBRARY_ARCHITECTURE ${_fxr_triplet})

# pkg-config (libgpiod for firmware/) must read the target's .pc files only, never the host's.
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/${_fxr_triplet}/pkgconfig:/usr/share/pkgconfig)
unset(ENV{PKG_CONFIG_PATH})

# -Wno-psabi: silences GCC's notes that passing std::span<int64> (and such) changed ABI in GCC 7.1
# (irrelevant: everything is built with this compiler).
set(CMAKE_CXX_FLAGS_INIT "-Wno-psabi")

# Run target programs (tests, gtest discovery) with the cross libc's dynamic loader.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-arm -L /usr/${_fxr_triplet})

# Build tools come from the host.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
