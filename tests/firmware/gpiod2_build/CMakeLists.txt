# Builds the firmware's GPIO lines against the libgpiod that pkg-config finds (pointed at Debian 13's
# packages by gpiod2_build_test.sh) and a probe that uses them; fails unless that is libgpiod 2.x.
cmake_minimum_required(VERSION 3.21)
project(fxr_gpiod2_build LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

add_library(fxr_warnings INTERFACE)
target_compile_options(fxr_warnings INTERFACE -Wall -Wextra -Wconversion -Wsign-conversion -Wshadow -Werror)

# The bus layer's headers and the host's result type, which firmware/drivers/CMakeLists.txt and
# host/platform/CMakeLists.txt define in the whole build.
add_library(fxr_bus INTERFACE)
add_library(fxr::bus ALIAS fxr_bus)
target_include_directories(fxr_bus INTERFACE ${FXR_FIRMWARE_DIR}/../drivers/panel/include)
add_library(fxr_result INTERFACE)
target_include_directories(fxr_result INTERFACE ${FXR_FIRMWARE_DIR}/../../host/platform)

include(${FXR_FIRMWARE_DIR}/gpiod.cmake)
if(NOT fxr_gpio_source STREQUAL "gpio_lines_v2.cpp")
    message(FATAL_ERROR "pkg-config found libgpiod ${LIBGPIOD_VERSION}, not 2.x")
endif()

add_executable(gpiod2_probe probe.cpp)
target_link_libraries(gpiod2_probe PRIVATE fxr_gpio_lines fxr_warnings)
