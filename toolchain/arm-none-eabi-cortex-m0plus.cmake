# Cross toolchain for an FPU-less Arm Cortex-M0+ (ARMv6-M), bare metal.
# Uses Debian 12's packages: gcc-arm-none-eabi (arm-none-eabi-g++ 12.2), libnewlib-arm-none-eabi and
# libstdc++-arm-none-eabi-dev (headers only: nothing links a C++ runtime).
#
#   cmake -S . -B build/m0 -G Ninja --toolchain toolchain/arm-none-eabi-cortex-m0plus.cmake
#
# configures the core and examples/bare_metal (a whole program: MinSizeRel unless a build type is
# given); tests/check_core_symbols.sh inspects the resulting libfxr.a for soft-float, heap and
# exception symbols.

# No operating system: CMake must not assume Linux headers, shared libraries or an rpath.
set(CMAKE_SYSTEM_NAME Generic)
# The core tests this for x86_64 (-mgeneral-regs-only); "arm" keeps that branch off.
set(CMAKE_SYSTEM_PROCESSOR arm)

# The cross compilers; CMake derives ar, ranlib and nm from the same arm-none-eabi- prefix.
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)

# -mcpu=cortex-m0plus -mthumb: ARMv6-M is Thumb-only (no ARM state, no hardware divide).
# -mfloat-abi=soft: there is no FPU, so any float/double operation becomes a call to a libgcc helper
#                   (__aeabi_fmul, __aeabi_d2iz, ...), which the symbol check then detects.
# -ffunction-sections -fdata-sections: one section per function/object, so a firmware link with
#                   --gc-sections drops what it does not use.
set(_fxr_m0_flags "-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft -ffunction-sections -fdata-sections")
set(CMAKE_C_FLAGS_INIT "${_fxr_m0_flags}")
# -fno-exceptions -fno-rtti: no unwinder, no type_info, no __cxa_* runtime on the target.
# -Wno-psabi: silences GCC's notes that passing std::span<int64> changed ABI in GCC 7.1 (irrelevant:
#             everything is built with this compiler).
set(CMAKE_CXX_FLAGS_INIT "${_fxr_m0_flags} -fno-exceptions -fno-rtti -Wno-psabi")
set(CMAKE_ASM_FLAGS_INIT "-mcpu=cortex-m0plus -mthumb")

# CMake's compiler checks cannot link without a linker script, so they only compile a library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Run build tools from the host, but never pick up host libraries or headers for the target.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
