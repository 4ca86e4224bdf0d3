# The LM3S6965 program (fxr-oled.elf) for qemu-system-arm -M lm3s6965evb: the core, the SSD0323
# driver (firmware/drivers/oled/), SSI0 (firmware/boards/lm3s6965/) and bodies baked by `fxr bake`,
# in the chip's 256 KB of flash and 64 KB of SRAM. A project of its own, configured with the M3 toolchain; the start-up code and
# semihosting are firmware/boards/cortex-m/'s. See README.md; build_oled.sh bakes and builds.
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
    message(FATAL_ERROR "configure with --toolchain toolchain/arm-none-eabi-cortex-m3.cmake")
endif()
set(FXR_BODY_HEADERS "" CACHE STRING
    "Headers written by `fxr bake MODEL.obj -o NAME.h --name NAME`, separated by ';'")
if(NOT FXR_BODY_HEADERS)
    message(FATAL_ERROR "FXR_BODY_HEADERS is empty: bake at least one body with the host's "
                        "`fxr bake MODEL.obj -o NAME.h --name NAME` and pass -DFXR_BODY_HEADERS=/path/NAME.h")
endif()
set(FXR_OLED_BAND_ROWS 32 CACHE STRING "Rows per band, 1 to 64: RAM (320 bytes a row) against speed (the body projected once a band)")
option(FXR_WERROR "Treat warnings as errors" OFF)
option(FXR_RECORD_LINK_INPUTS "Record every file each link reads in NAME.link.d (tests/deps)" OFF)
if(FXR_RECORD_LINK_INPUTS)
    add_link_options("LINKER:--dependency-file=$<TARGET_PROPERTY:NAME>.link.d")
endif()

cmake_path(GET CMAKE_CURRENT_SOURCE_DIR PARENT_PATH _fxr_firmware_dir)
cmake_path(GET _fxr_firmware_dir PARENT_PATH _fxr_root)
set(_fxr_cortex_m ${_fxr_firmware_dir}/boards/cortex-m)
set(_fxr_board ${_fxr_firmware_dir}/boards/lm3s6965)

set(FXR_WARNING_FLAGS -Wall -Wextra -Wconversion -Wsign-conversion -Wshadow $<$<BOOL:${FXR_WERROR}>:-Werror>)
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
add_subdirectory(${_fxr_root} ${CMAKE_CURRENT_BINARY_DIR}/fxr)

# baked_bodies.hpp: one #include and one table entry per baked header (firmware/fxr-m3's form).
set(FXR_BAKED_INCLUDES "")
set(FXR_BAKED_ENTRIES "")
set(_fxr_counts "")
foreach(_fxr_header IN LISTS FXR_BODY_HEADERS)
    if(NOT IS_ABSOLUTE ${_fxr_header} OR NOT EXISTS ${_fxr_header})
        message(FATAL_ERROR "FXR_BODY_HEADERS: ${_fxr_header} is not the absolute path of a file")
    endif()
    get_filename_component(_fxr_name ${_fxr_header} NAME_WE)
    string(APPEND FXR_BAKED_INCLUDES "#include \"${_fxr_header}\"\n")
    string(APPEND FXR_BAKED_ENTRIES "    {\"${_fxr_name}\", &fxr::baked::${_fxr_name}::body},\n")
    list(APPEND _fxr_counts "fxr::baked::${_fxr_name}::vertex_count")
    list(APPEND _fxr_triangle_counts "fxr::baked::${_fxr_name}::triangle_count")
endforeach()
list(JOIN _fxr_counts ", " FXR_BAKED_VERTEX_COUNTS)
list(JOIN _fxr_triangle_counts ", " FXR_BAKED_TRIANGLE_COUNTS)
configure_file(${_fxr_firmware_dir}/fxr-m3/baked_bodies.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/baked_bodies.hpp @ONLY)

add_executable(fxr-oled main.cpp ${_fxr_board}/ssi0_transport.cpp ${_fxr_cortex_m}/startup.cpp ${_fxr_cortex_m}/semihosting.cpp)
set_target_properties(fxr-oled PROPERTIES SUFFIX .elf)
target_include_directories(fxr-oled PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${_fxr_cortex_m} ${_fxr_board}
                           ${_fxr_firmware_dir}/drivers/oled)
target_link_options(fxr-oled PRIVATE -T ${_fxr_board}/lm3s6965.ld
                    -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/fxr-oled.map)
set_target_properties(fxr-oled PROPERTIES LINK_DEPENDS ${_fxr_board}/lm3s6965.ld)
# Linked without libstdc++ (firmware/fxr-m3/CMakeLists.txt says why): newlib's libc for
# memcpy/memset/strcmp, libgcc for the 64-bit division helpers.
target_link_options(fxr-oled PRIVATE -nodefaultlibs)
target_compile_options(fxr-oled PRIVATE ${FXR_WARNING_FLAGS})
target_compile_definitions(fxr-oled PRIVATE FXR_OLED_BAND_ROWS=${FXR_OLED_BAND_ROWS})
target_link_libraries(fxr-oled PRIVATE fxr::core c gcc)
