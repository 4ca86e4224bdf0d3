# The Cortex-M3 program (fxr-m3.elf) for qemu-system-arm -M mps2-an385: the core on the board
# (firmware/boards: start-up code, semihosting, the linker script) with bodies baked by `fxr bake`,
# and the float twin's fxr-twin.elf. A project of its own, configured with the M3 toolchain (its
# presets, CMakePresets.json); see README.md.
#
#   cmake -S firmware/fxr-m3 -B build/m3 -G Ninja --toolchain $PWD/toolchain/arm-none-eabi-cortex-m3.cmake \
#         -DFXR_BODY_HEADERS="/tmp/bodies/bunny.h;/tmp/bodies/teddy.h"
cmake_minimum_required(VERSION 3.21)
project(fxr_baremetal LANGUAGES CXX)

include(${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/fxr_program_project.cmake)
set(FXR_TWIN_HEADERS "" CACHE STRING "Headers written by bench's `fxr_bake_twin MODEL.obj NAME.h NAME`, separated by ';'")

# The core as a program adds it: the repository's top level inside this project builds fxr::core
# alone (not the top-level project, and a Generic system), with the board (fxr::mps2_an385), the
# panel drivers (fxr::panel: tests/cross checks their symbols in this build), the float twin
# (fxr::float_twin) when there are twin bodies, and fxr_add_firmware (cmake/fxr_firmware.cmake).
set(FXR_PANEL_DRIVERS ON)
set(FXR_BOARDS ON)
if(FXR_TWIN_HEADERS)
    set(FXR_FLOAT_TWIN ON)
endif()
add_subdirectory(${_fxr_root} ${CMAKE_CURRENT_BINARY_DIR}/fxr)

# fxr-m3.elf, the core's program: its figures are the soft-float ABI's (the core has no float), so a
# hard-float build (the m4f preset: its toolchain file sets FXR_ARM_FLOAT_ABI to hard) leaves it out.
if(NOT FXR_ARM_FLOAT_ABI STREQUAL "hard")
    include(fxr_m3_program.cmake)
endif()

# fxr-twin.elf, the bench's float twin (bench/float_renderer.hpp) on the same board, when
# FXR_TWIN_HEADERS names bodies baked by bench's fxr_bake_twin (each also in FXR_BODY_HEADERS: the
# core's body, for `compare`). The twin is compiled as the host's is (-fno-math-errno: sqrtf one
# instruction with an FPU); newlib's libm for what stays a call (lrintf, tanf, fmaxf).
if(FXR_TWIN_HEADERS)
    fxr_add_firmware(fxr-twin SOURCES frame_report.cpp twin_main.cpp
                     LIBRARIES fxr::mps2_an385 fxr::float_twin fxr::core m)
    target_compile_options(fxr-twin PRIVATE -fno-math-errno)
    fxr_bake_bodies(TARGET fxr-twin TEMPLATE ${CMAKE_CURRENT_SOURCE_DIR}/baked_twin_bodies.hpp.in
                    HEADERS ${FXR_BODY_HEADERS} TWIN_HEADERS ${FXR_TWIN_HEADERS})
endif()
