# The Cortex-M3 program (fxr-m3.elf) for qemu-system-arm -M mps2-an385: the core, start-up code,
# semihosting and bodies baked by `fxr bake`. A project of its own, configured with the M3
# toolchain; see README.md.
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
set(_fxr_cortex_m ${_fxr_firmware_dir}/boards/cortex-m)
set(_fxr_linker_script ${_fxr_firmware_dir}/boards/mps2-an385/mps2_an385.ld)

# The warnings of the project's own code (the core applies them itself).
set(FXR_WARNING_FLAGS -Wall -Wextra -Wconversion -Wsign-conversion -Wshadow $<$<BOOL:${FXR_WERROR}>:-Werror>)

# -g everywhere, core included: bench/arm_counts.sh names the source line of each 64-bit division call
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
set(_fxr_core_names "")
foreach(_fxr_header IN LISTS FXR_BODY_HEADERS)
    if(NOT IS_ABSOLUTE ${_fxr_header} OR NOT EXISTS ${_fxr_header})
        message(FATAL_ERROR "FXR_BODY_HEADERS: ${_fxr_header} is not the absolute path of a file")
    endif()
    get_filename_component(_fxr_name ${_fxr_header} NAME_WE)
    list(APPEND _fxr_core_names ${_fxr_name})
    string(APPEND FXR_BAKED_INCLUDES "#include \"${_fxr_header}\"\n")
    string(APPEND FXR_BAKED_ENTRIES "    {\"${_fxr_name}\", &fxr::baked::${_fxr_name}::body},\n")
    list(APPEND _fxr_counts "fxr::baked::${_fxr_name}::vertex_count")
    list(APPEND _fxr_triangle_counts "fxr::baked::${_fxr_name}::triangle_count")
endforeach()
list(JOIN _fxr_counts ", " FXR_BAKED_VERTEX_COUNTS)
list(JOIN _fxr_triangle_counts ", " FXR_BAKED_TRIANGLE_COUNTS)
configure_file(baked_bodies.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/baked_bodies.hpp @ONLY)

# The programs link without libstdc++ (-nodefaultlibs): they and the core use no exceptions, RTTI,
# heap or iostreams, so no C++ runtime is needed; newlib's libc gives memcpy/memset and libgcc the
# 64-bit division helpers (and, for the soft-float twin, the float ones). Debian's arm-none-eabi
# libstdc++.a is a package of its own (libstdc++-arm-none-eabi-newlib, 1.5 GB installed) that a
# firmware build need not install.
function(fxr_baremetal_program target)
    add_executable(${target} ${_fxr_cortex_m}/startup.cpp ${_fxr_cortex_m}/semihosting.cpp frame_report.cpp ${ARGN})
    set_target_properties(${target} PROPERTIES SUFFIX .elf LINK_DEPENDS ${_fxr_linker_script})
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${_fxr_cortex_m})
    target_link_options(${target} PRIVATE -T ${_fxr_linker_script}
                        -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${target}.map -nodefaultlibs)
    target_compile_options(${target} PRIVATE ${FXR_WARNING_FLAGS})
endfunction()

# fxr-m3.elf, the core's program: its figures are the soft-float ABI's (the core has no float), so a
# hard-float build (FXR_ARM_FLOAT_ABI=hard, for the twin) leaves it out.
if(NOT FXR_ARM_FLOAT_ABI STREQUAL "hard")
    fxr_baremetal_program(fxr-m3 main.cpp)
    target_link_libraries(fxr-m3 PRIVATE fxr::core c gcc)
endif()

# fxr-twin.elf, the bench's float twin (bench/float_renderer.hpp) on the same board, when
# FXR_TWIN_HEADERS names bodies baked by bench's fxr_bake_twin (each also in FXR_BODY_HEADERS: the
# core's body, for `compare`). Compiled as the host's twin is (-fno-math-errno: sqrtf one
# instruction with an FPU); newlib's libm for what stays a call (lrintf, tanf, fmaxf).
set(FXR_TWIN_HEADERS "" CACHE STRING "Headers written by bench's `fxr_bake_twin MODEL.obj NAME.h NAME`, separated by ';'")
if(FXR_TWIN_HEADERS)
    set(FXR_TWIN_INCLUDES "")
    set(FXR_TWIN_ENTRIES "")
    set(_fxr_twin_counts "")
    set(_fxr_twin_triangle_counts "")
    foreach(_fxr_header IN LISTS FXR_TWIN_HEADERS)
        if(NOT IS_ABSOLUTE ${_fxr_header} OR NOT EXISTS ${_fxr_header})
            message(FATAL_ERROR "FXR_TWIN_HEADERS: ${_fxr_header} is not the absolute path of a file")
        endif()
        get_filename_component(_fxr_name ${_fxr_header} NAME_WE)
        if(NOT _fxr_name IN_LIST _fxr_core_names)
            message(FATAL_ERROR "FXR_TWIN_HEADERS: ${_fxr_header} has no core body of its name in FXR_BODY_HEADERS")
        endif()
        string(APPEND FXR_TWIN_INCLUDES "#include \"${_fxr_header}\"\n")
        string(APPEND FXR_TWIN_ENTRIES
               "    {\"${_fxr_name}\", &fxr::baked_twin::${_fxr_name}::body, &fxr::baked::${_fxr_name}::body},\n")
        list(APPEND _fxr_twin_counts "std::size(fxr::baked_twin::${_fxr_name}::positions)")
        list(APPEND _fxr_twin_triangle_counts "std::size(fxr::baked_twin::${_fxr_name}::triangles)")
    endforeach()
    list(JOIN _fxr_twin_counts ", " FXR_TWIN_VERTEX_COUNTS)
    list(JOIN _fxr_twin_triangle_counts ", " FXR_TWIN_TRIANGLE_COUNTS)
    configure_file(baked_twin_bodies.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/baked_twin_bodies.hpp @ONLY)
    fxr_baremetal_program(fxr-twin twin_main.cpp ${_fxr_root}/bench/float_renderer.cpp ${_fxr_root}/bench/float_view.cpp)
    target_include_directories(fxr-twin PRIVATE ${_fxr_root}/bench)
    target_compile_options(fxr-twin PRIVATE -fno-math-errno)
    target_link_libraries(fxr-twin PRIVATE fxr::core m c gcc)
endif()
