# The part of the bare-metal Arm toolchains (arm-none-eabi-cortex-*.cmake) that is the same for all:
# Debian 12's gcc-arm-none-eabi (arm-none-eabi-g++ 12.2), libnewlib-arm-none-eabi and
# libstdc++-arm-none-eabi-dev (headers only: nothing links a C++ runtime). The including file sets
# _fxr_cpu_flags (the CPU, Thumb, the float ABI and FPU) and FXR_ARM_FLOAT_ABI (soft or hard). What
# the project asks of code without an OS (no exceptions, RTTI or start files, sections for
# --gc-sections) is CMake's: cmake/fxr_firmware.cmake.

# No operating system: CMake must not assume Linux headers, shared libraries or an rpath.
set(CMAKE_SYSTEM_NAME Generic)
# The core tests this for x86_64 (-mgeneral-regs-only); "arm" keeps that branch off.
set(CMAKE_SYSTEM_PROCESSOR arm)

# The cross compilers; CMake derives ar, ranlib, nm and objcopy from the same arm-none-eabi- prefix.
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)

set(CMAKE_C_FLAGS_INIT "${_fxr_cpu_flags}")
# -Wno-psabi: silences GCC's notes that passing std::span<int64> (and such) changed ABI in GCC 7.1
# (irrelevant: everything is built with this compiler).
set(CMAKE_CXX_FLAGS_INIT "${_fxr_cpu_flags} -Wno-psabi")
set(CMAKE_ASM_FLAGS_INIT "${_fxr_cpu_flags}")

# CMake's compiler checks cannot link without a linker script, so they only compile a library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Run build tools from the host, but never pick up host libraries or headers for the target.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
