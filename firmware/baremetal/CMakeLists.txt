# The Cortex-M3 program (fxr-m3.elf) for qemu-system-arm -M mps2-an385: the core, start-up code,
# semihosting and bodies baked by `fxr bake`. A project of its own, configured with the M3
# toolchain; see README.md.
#
#   cmake -S firmware/baremetal -B build/m3 -G Ninja --toolchain $PWD/toolchain/arm-none-eabi-cortex-m3.cmake \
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
    message(FATAL_ERROR "configure with --toolchain toolchain/arm-none-eabi-cortex-m3.cmake")
endif()
set(FXR_BODY_HEADERS "" CACHE STRING
    "Headers written by `fxr bake MODEL.obj -o NAME.h --name NAME`, separated by ';'")
if(NOT FXR_BODY_HEADERS)
    message(FATAL_ERROR "FXR_BODY_HEADERS is empty: bake at least one body with the host's "
                        "`fxr bake MODEL.obj -o NAME.h --name NAME` and pass -DFXR_BODY_HEADERS=/path/NAME.h")
endif()
option(FXR_WERROR "Treat warnings as errors" OFF)
option(FXR_RECORD_LINK_INPUTS "Record every file each link reads in NAME.link.d (tests/deps)" OFF)
if(FXR_RECORD_LINK_INPUTS)
    add_link_options("LINKER:--dependency-file=$<TARGET_PROPERTY:NAME>.link.d")
endif()

cmake_path(GET CMAKE_CURRENT_SOURCE_DIR PARENT_PATH _fxr_firmware_dir)
cmake_path(GET _fxr_firmware_dir PARENT_PATH _fxr_root)

# The warnings of the project's own code (the core applies them itself).
set(FXR_WARNING_FLAGS -Wall -Wextra -Wconversion -Wsign-conversion -Wshadow $<$<BOOL:${FXR_WERROR}>:-Werror>)

# -g everywhere, core included: count_m3.sh names the source line of each 64-bit division call
# (addr2line). Debug information changes no instruction.
add_compile_options(-g)
# The core as a program adds it: the repository's top level inside this project builds fxr::core
# alone (not the top-level project, and a Generic system), and the panel drivers (fxr::panel) for
# the programs that drive a display (tests/cross checks their symbols in this build).
set(FXR_PANEL_DRIVERS ON)
add_subdirectory(${_fxr_root} ${CMAKE_CURRENT_BINARY_DIR}/fxr)

# baked_bodies.hpp: one #include and one table entry per baked header.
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
configure_file(baked_bodies.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/baked_bodies.hpp @ONLY)

add_executable(fxr-m3 startup.cpp semihosting.cpp main.cpp)
set_target_properties(fxr-m3 PROPERTIES SUFFIX .elf)
target_include_directories(fxr-m3 PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${_fxr_root}/tests/integration)
target_link_options(fxr-m3 PRIVATE -T ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an385.ld
                    -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/fxr-m3.map)
set_target_properties(fxr-m3 PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an385.ld)
# Linked without libstdc++ (-nodefaultlibs): the program and the core use no exceptions, RTTI,
# heap or iostreams, so no C++ runtime is needed; newlib's libc gives memcpy/memset and libgcc the
# 64-bit division helpers. Debian's arm-none-eabi libstdc++.a is a package of its own
# (libstdc++-arm-none-eabi-newlib, 1.5 GB installed) that a firmware build need not install.
target_link_options(fxr-m3 PRIVATE -nodefaultlibs)
target_compile_options(fxr-m3 PRIVATE ${FXR_WARNING_FLAGS})
target_link_libraries(fxr-m3 PRIVATE fxr::core c gcc)
