# The LM3S6965 program (fxr-oled.elf) for qemu-system-arm -M lm3s6965evb: the core, the SSD0323
# driver (fxr::oled), the board (fxr::lm3s6965: start-up, semihosting, the linker script, SSI0) and
# bodies baked by `fxr bake`, in the chip's 256 KB of flash and 64 KB of SRAM. A project of its own,
# configured with the M3 toolchain (its preset, CMakePresets.json). See README.md; build_oled.sh
# bakes and builds.
#
#   cmake -S firmware/fxr-oled -B build/oled -G Ninja --toolchain $PWD/toolchain/arm-none-eabi-cortex-m3.cmake \
#         -DFXR_BODY_HEADERS="/tmp/bodies/teddy.h;/tmp/bodies/kocka.h"
cmake_minimum_required(VERSION 3.21)
project(fxr_lm3s6965 LANGUAGES CXX)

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
set(FXR_OLED_BAND_ROWS 32 CACHE STRING "Rows per band, 1 to 64: RAM (320 bytes a row) against speed (the body projected once a band)")
option(FXR_WERROR "Treat warnings as errors" OFF)
option(FXR_RECORD_LINK_INPUTS "Record every file each link reads in NAME.link.d (tests/deps)" OFF)
if(FXR_RECORD_LINK_INPUTS)
    add_link_options("LINKER:--dependency-file=$<TARGET_PROPERTY:NAME>.link.d")
endif()

# -g: count_oled.sh names functions from the symbols; debug information changes no instruction.
add_compile_options(-g)
# The core as this program uses it (include/fxr/config.hpp): Gouraud shading, one-channel lighting
# with one light and neither specular nor distance term, the one target it renders into (4-bit
# grey). Everything on, the pipeline's templates alone would take 800 KB of the 256 KB of flash.
foreach(_fxr_off WITH_WIRE WITH_FLAT WITH_PHONG WITH_PERSPECTIVE WITH_RGB WITH_SPECULAR WITH_DISTANCE TARGET_RGB565 TARGET_GRAY8)
    set(FXR_${_fxr_off} OFF CACHE BOOL "" FORCE)
endforeach()
set(FXR_WITH_GOURAUD ON CACHE BOOL "" FORCE)
set(FXR_TARGET_GRAY4 ON CACHE BOOL "" FORCE)
set(FXR_MAX_LIGHTS 1 CACHE STRING "" FORCE)
# The board (fxr::lm3s6965) and fxr_add_firmware (cmake/fxr_firmware.cmake) with the core.
set(FXR_BOARDS ON)
cmake_path(GET CMAKE_CURRENT_SOURCE_DIR PARENT_PATH _fxr_firmware_dir)
cmake_path(GET _fxr_firmware_dir PARENT_PATH _fxr_root)
include(${_fxr_root}/cmake/fxr_firmware.cmake)  # the bare-metal compile options, for this program too
add_subdirectory(${_fxr_root} ${CMAKE_CURRENT_BINARY_DIR}/fxr)

fxr_add_firmware(fxr-oled SOURCES main.cpp LIBRARIES fxr::lm3s6965 fxr::oled fxr::core BODIES ${FXR_BODY_HEADERS})
target_compile_definitions(fxr-oled PRIVATE FXR_OLED_BAND_ROWS=${FXR_OLED_BAND_ROWS})
