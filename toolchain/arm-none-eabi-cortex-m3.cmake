# Cross toolchain for an FPU-less Arm Cortex-M3 (ARMv7-M), bare metal (the shared part:
# arm-none-eabi.cmake): firmware/fxr-m3 under qemu-system-arm -M mps2-an385 (an FPGA image with a
# Cortex-M3), firmware/fxr-oled on the LM3S6965, the preset m3 (the core and the examples).
#
#   cmake --preset m3 && cmake --build --preset m3
#
# -mcpu=cortex-m3 -mthumb: ARMv7-M is Thumb-2 only; it has a 32-bit hardware divide (sdiv/udiv)
#                   but no 64-bit one, so int64 divisions call libgcc's __aeabi_ldivmod/uldivmod.
# -mfloat-abi=soft: there is no FPU, so any float/double operation becomes a libgcc helper call.
set(_fxr_cpu_flags "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
set(FXR_ARM_FLOAT_ABI soft)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
