# The part of the Arm Linux toolchains (aarch64-linux-gnu.cmake, arm-linux-gnueabihf.cmake) that is
# the same for both: Debian multiarch with qemu-user. The including file sets CMAKE_SYSTEM_PROCESSOR,
# _fxr_triplet (aarch64-linux-gnu, arm-linux-gnueabihf) and _fxr_qemu (qemu-aarch64, qemu-arm).

set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_C_COMPILER ${_fxr_triplet}-gcc)
set(CMAKE_CXX_COMPILER ${_fxr_triplet}-g++)

# Multiarch, not a sysroot: the target's libraries live in /usr/lib/TRIPLET beside the host's, its
# headers in /usr/include (shared) and /usr/include/TRIPLET. Debian's cross compiler searches both
# by itself; this tells CMake's find_library/find_package to look in the target's directory (and so
# never in /usr/lib/x86_64-linux-gnu).
set(CMAKE_LIBRARY_ARCHITECTURE ${_fxr_triplet})

# pkg-config (libgpiod for firmware/) must read the target's .pc files only, never the host's.
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/${_fxr_triplet}/pkgconfig:/usr/share/pkgconfig)
unset(ENV{PKG_CONFIG_PATH})

# -Wno-psabi: silences GCC's notes that passing std::span<int64> (and such) changed ABI in GCC 7.1
# (irrelevant: everything is built with this compiler).
set(CMAKE_CXX_FLAGS_INIT "-Wno-psabi")

# Run target programs (tests, gtest discovery) with the cross libc's dynamic loader.
set(CMAKE_CROSSCOMPILING_EMULATOR ${_fxr_qemu} -L /usr/${_fxr_triplet})

# Build tools come from the host.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
