# Cross toolchain for an Arm Cortex-M4F (ARMv7E-M with its single-precision FPU), hard-float ABI,
# bare metal (the shared part: arm-none-eabi.cmake): firmware/fxr-m3's float twin (fxr-twin.elf)
# with the FPU, the preset m4f of firmware/fxr-m3/CMakePresets.json. The core's figures are the
# soft-float ABI's (arm-none-eabi-cortex-m4.cmake): it has no float.
#
# -mfloat-abi=hard -mfpu=fpv4-sp-d16: float operations are FPU instructions, float arguments in
#                   FPU registers (the reset handler enables the FPU: __ARM_FP).
set(_fxr_cpu_flags "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(FXR_ARM_FLOAT_ABI hard)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
