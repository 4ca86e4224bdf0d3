# Cross toolchain for an FPU-less Arm Cortex-M0+ (ARMv6-M), bare metal (the shared part:
# arm-none-eabi.cmake). The preset m0plus (CMakePresets.json) configures the core, the panel
# drivers and examples/bare_metal* with it; firmware/fxr-m3's preset m0plus the bench program.
#
#   cmake --preset m0plus && cmake --build --preset m0plus
#
# -mcpu=cortex-m0plus -mthumb: ARMv6-M is Thumb-only (no ARM state, no hardware divide, no
#                   32x32->64 multiply).
# -mfloat-abi=soft: there is no FPU, so any float/double operation becomes a call to a libgcc helper
#                   (__aeabi_fmul, __aeabi_d2iz, ...), which tests/check_core_symbols.sh detects.
set(_fxr_cpu_flags "-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft")
set(FXR_ARM_FLOAT_ABI soft)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
