# The Cortex-M3 program (fxr-m3.elf) for qemu-system-arm -M mps2-an385: the core on the board
# (firmware/boards: start-up code, semihosting, the linker script) with bodies baked by `fxr bake`,
# and the float twin's fxr-twin.elf. A project of its own, configured with the M3 toolchain (its
# presets, CMakePresets.json); see README.md.
#
#   cmake -S firmware/fxr-m3 -B build/m3 -G Ninja --toolchain $PWD/toolchain/arm-none-eabi-cortex-m3.cmake \
#         -DFXR_BODY_HEADERS="/tmp/bodies/bunny.h;/tmp/bodies/teddy.h"
cmake_minimum_required(VERSION 3.21)
project(fxr_baremetal LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()

if(NOT CMAKE_SYSTEM_PROCESSOR STREQUAL "arm" OR NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
    message(FATAL_ERROR "configure with a preset of CMakePresets.json here (a toolchain/arm-none-eabi-cortex-*.cmake)")
endif()
set(FXR_BODY_HEADERS "" CACHE STRING
    "Headers written by `fxr bake MODEL.obj -o NAME.h --name NAME`, separated by ';'")
set(FXR_TWIN_HEADERS "" CACHE STRING "Headers written by bench's `fxr_bake_twin MODEL.obj NAME.h NAME`, separated by ';'")
option(FXR_WERROR "Treat warnings as errors" OFF)
option(FXR_RECORD_LINK_INPUTS "Record every file each link reads in NAME.link.d (tests/deps)" OFF)
if(FXR_RECORD_LINK_INPUTS)
    add_link_options("LINKER:--dependency-file=$<TARGET_PROPERTY:NAME>.link.d")
endif()

# -g everywhere, core included: bench/arm_counts.sh names the source line of each 64-bit division call
# (addr2line). Debug information changes no instruction.
add_compile_options(-g)
# The core as a program adds it: the repository's top level inside this project builds fxr::core
# alone (not the top-level project, and a Generic system), with the board (fxr::mps2_an385), the
# panel drivers (fxr::panel: tests/cross checks their symbols in this build), the float twin
# (fxr::float_twin) when there are twin bodies, and fxr_add_firmware (cmake/fxr_firmware.cmake).
set(FXR_PANEL_DRIVERS ON)
set(FXR_BOARDS ON)
if(FXR_TWIN_HEADERS)
    set(FXR_FLOAT_TWIN ON)
endif()
cmake_path(GET CMAKE_CURRENT_SOURCE_DIR PARENT_PATH _fxr_firmware_dir)
cmake_path(GET _fxr_firmware_dir PARENT_PATH _fxr_root)
include(${_fxr_root}/cmake/fxr_firmware.cmake)  # the bare-metal compile options, for this program too
add_subdirectory(${_fxr_root} ${CMAKE_CURRENT_BINARY_DIR}/fxr)

# fxr-m3.elf, the core's program: its figures are the soft-float ABI's (the core has no float), so a
# hard-float build (the m4f preset: its toolchain file sets FXR_ARM_FLOAT_ABI to hard) leaves it out.
if(NOT FXR_ARM_FLOAT_ABI STREQUAL "hard")
    fxr_add_firmware(fxr-m3 SOURCES frame_report.cpp main.cpp LIBRARIES fxr::mps2_an385 fxr::core
                     BODIES ${FXR_BODY_HEADERS})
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
