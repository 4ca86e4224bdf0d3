# Cross toolchain for an FPU-less Arm Cortex-M3 (ARMv7-M), bare metal: the firmware in
# firmware/fxr-m3/, run under qemu-system-arm -M mps2-an385 (an FPGA image with a Cortex-M3).
# Uses Debian 12's packages: gcc-arm-none-eabi (arm-none-eabi-g++ 12.2), libnewlib-arm-none-eabi and
# libstdc++-arm-none-eabi-dev.
#
#   cmake -S firmware/fxr-m3 -B build/m3 -G Ninja --toolchain $PWD/toolchain/arm-none-eabi-cortex-m3.cmake \
#         -DFXR_BODY_HEADERS="/tmp/bodies/bunny.h;/tmp/bodies/teddy.h"
#
# See firmware/fxr-m3/README.md.

# No operating system: CMake must not assume Linux headers, shared libraries or an rpath.
set(CMAKE_SYSTEM_NAME Generic)
# The core tests this for x86_64 (-mgeneral-regs-only); "arm" keeps that branch off.
set(CMAKE_SYSTEM_PROCESSOR arm)

# The cross compilers; CMake derives ar, ranlib, nm and objcopy from the same arm-none-eabi- prefix.
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)

# -mcpu=cortex-m3 -mthumb: ARMv7-M is Thumb-2 only; it has a 32-bit hardware divide (sdiv/udiv)
#                   but no 64-bit one, so int64 divisions call libgcc's __aeabi_ldivmod/uldivmod.
# -mfloat-abi=soft: there is no FPU, so any float/double operation becomes a libgcc helper call
#                   (unless FXR_ARM_FLOAT_ABI=hard, below).
# -ffunction-sections -fdata-sections: one section per function/object, so the link with
#                   --gc-sections drops what the program does not use.
# FXR_ARM_CPU (cortex-m3 by default) builds the same program for another Cortex-M to count it
# (bench/arm_counts.sh): cortex-m0plus (ARMv6-M: no hardware divide, no 32x32->64 multiply; its
# code runs unchanged on the M3 board) or cortex-m4 (its soft-float ABI: the core has no float; run
# on mps2-an386).
# FXR_ARM_FLOAT_ABI=hard (with cortex-m4 only) builds for the Cortex-M4F's single-precision FPU:
# -mfloat-abi=hard -mfpu=fpv4-sp-d16. Only the float twin's program is built so (its libfxr is the
# same integer code, compiled to link with it); the core's figures are the soft-float ABI's.
if(NOT FXR_ARM_CPU)
    set(FXR_ARM_CPU cortex-m3)
endif()
if(NOT FXR_ARM_FLOAT_ABI)
    set(FXR_ARM_FLOAT_ABI soft)
endif()
if(FXR_ARM_FLOAT_ABI STREQUAL "hard" AND FXR_ARM_CPU STREQUAL "cortex-m4")
    set(_fxr_float_flags "-mfloat-abi=hard -mfpu=fpv4-sp-d16")
elseif(FXR_ARM_FLOAT_ABI STREQUAL "soft")
    set(_fxr_float_flags "-mfloat-abi=soft")
else()
    message(FATAL_ERROR "FXR_ARM_FLOAT_ABI must be soft, or hard with FXR_ARM_CPU=cortex-m4")
endif()
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES FXR_ARM_CPU FXR_ARM_FLOAT_ABI)
set(_fxr_m3_flags "-mcpu=${FXR_ARM_CPU} -mthumb ${_fxr_float_flags} -ffunction-sections -fdata-sections")
set(CMAKE_C_FLAGS_INIT "${_fxr_m3_flags}")
# -fno-exceptions -fno-rtti: no unwinder, no type_info, no __cxa_* runtime on the target.
# -fno-threadsafe-statics: no guard calls for function-local statics (one thread, no RTOS).
# -Wno-psabi: silences GCC's notes that passing std::span<int64> changed ABI in GCC 7.1 (irrelevant:
#             everything is built with this compiler).
set(CMAKE_CXX_FLAGS_INIT "${_fxr_m3_flags} -fno-exceptions -fno-rtti -fno-threadsafe-statics -Wno-psabi")
set(CMAKE_ASM_FLAGS_INIT "-mcpu=${FXR_ARM_CPU} -mthumb ${_fxr_float_flags}")
# No C library start files: firmware/boards/cortex-m/startup.cpp is the reset handler; newlib's libc is
# linked only for memcpy/memset, libgcc for the 64-bit division helpers.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-nostartfiles -Wl,--gc-sections")

# CMake's compiler checks cannot link without a linker script, so they only compile a library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Run build tools from the host, but never pick up host libraries or headers for the target.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
