cmake_minimum_required(VERSION 3.21)
project(fxr VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FXR_CORE_ONLY "Build only the core library (bare-metal cross builds)" OFF)
option(FXR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FXR_WERROR "Treat warnings as errors" OFF)
option(FXR_FUZZ "Build only the core and the libFuzzer targets (needs clang)" OFF)
option(FXR_RECORD_LINK_INPUTS "Record every file each link reads in NAME.link.d (tests/deps)" OFF)
if(FXR_RECORD_LINK_INPUTS)
    add_link_options("LINKER:--dependency-file=$<TARGET_PROPERTY:NAME>.link.d")
endif()

# Warnings for the project's own code (not for dependencies).
add_library(fxr_warnings INTERFACE)
target_compile_options(fxr_warnings INTERFACE -Wall -Wextra -Wconversion -Wsign-conversion -Wshadow
                       $<$<BOOL:${FXR_WERROR}>:-Werror>)
# GCC 12 at -O3 reports a false -Wrestrict inside std::string's operator+ (GCC bug 105651).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(fxr_warnings INTERFACE -Wno-restrict)
endif()

if(FXR_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()

if(FXR_FUZZ)
    # Coverage instrumentation for everything, so that libFuzzer is guided by the core's branches.
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_subdirectory(src)

if(FXR_FUZZ)
    add_subdirectory(tests/fuzz)
elseif(NOT FXR_CORE_ONLY)
    add_subdirectory(host)
    add_subdirectory(firmware)
    include(CTest)
    if(BUILD_TESTING)
        add_subdirectory(tests)
    endif()
    add_subdirectory(bench)
endif()
