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

include(${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/fxr_program_project.cmake)
set(FXR_OLED_BAND_ROWS 32 CACHE STRING "Rows per band, 1 to 64: RAM (320 bytes a row) against speed (the body projected once a band)")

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
add_subdirectory(${_fxr_root} ${CMAKE_CURRENT_BINARY_DIR}/fxr)

fxr_add_firmware(fxr-oled SOURCES main.cpp LIBRARIES fxr::lm3s6965 fxr::oled fxr::core BODIES ${FXR_BODY_HEADERS})
target_compile_definitions(fxr-oled PRIVATE FXR_OLED_BAND_ROWS=${FXR_OLED_BAND_ROWS})
