# What a bare-metal program's own project (firmware/fxr-m3, firmware/fxr-oled) sets first, included
# right after its project(): C++20 without extensions, Release by default, a stop unless a Cortex-M
# preset configured it, the baked bodies it is given (FXR_BODY_HEADERS), warnings as errors and the
# link inputs' record as options, and -g everywhere, core included (the counting scripts name
# functions and source lines from the symbols: bench/arm_counts.sh, firmware/fxr-oled/count_oled.sh;
# debug information changes no instruction). Sets _fxr_root, the repository's top level, which the
# program adds after choosing the core's options: add_subdirectory(${_fxr_root} ...).
include_guard(DIRECTORY)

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
option(FXR_WERROR "Treat warnings as errors" OFF)
option(FXR_RECORD_LINK_INPUTS "Record every file each link reads in NAME.link.d (tests/deps)" OFF)
if(FXR_RECORD_LINK_INPUTS)
    add_link_options("LINKER:--dependency-file=$<TARGET_PROPERTY:NAME>.link.d")
endif()
add_compile_options(-g)

cmake_path(GET CMAKE_CURRENT_LIST_DIR PARENT_PATH _fxr_root)
include(${CMAKE_CURRENT_LIST_DIR}/fxr_firmware.cmake)  # the bare-metal compile options, for the program too
