# Cross toolchain for an Arm Cortex-M4 (ARMv7E-M) with the soft-float ABI, bare metal (the shared
# part: arm-none-eabi.cmake): the core's figures on the M4 (it has no float), run on qemu's
# mps2-an386; arm-none-eabi-cortex-m4f.cmake uses its FPU.
#
#   cmake --preset m4 && cmake --build --preset m4
#
# -mcpu=cortex-m4 -mthumb: Thumb-2 with the DSP extension (single-cycle 32x32->64 multiply-accumulate);
#                   no 64-bit divide.
# -mfloat-abi=soft: float/double operations are libgcc helper calls, as on the FPU-less CPUs.
set(_fxr_cpu_flags "-mcpu=cortex-m4 -mthumb -mfloat-abi=soft")
set(FXR_ARM_FLOAT_ABI soft)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
