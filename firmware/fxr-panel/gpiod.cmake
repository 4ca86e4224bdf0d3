# libgpiod through pkg-config, and the GpioLines implementation for its API: gpio_lines_v1.cpp for
# 1.x (Debian 12, Raspberry Pi OS), gpio_lines_v2.cpp for 2.x (Debian 13). Defines the static library
# fxr_gpio_lines. Included by firmware/fxr-panel/CMakeLists.txt and by the libgpiod 2.x build test
# (tests/firmware/gpiod2_build), which points pkg-config at Debian 13's packages.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBGPIOD REQUIRED IMPORTED_TARGET libgpiod)
if(LIBGPIOD_VERSION VERSION_GREATER_EQUAL 2)
    set(fxr_gpio_source gpio_lines_v2.cpp)
else()
    set(fxr_gpio_source gpio_lines_v1.cpp)
endif()
message(STATUS "fxr-panel: libgpiod ${LIBGPIOD_VERSION}, using ${fxr_gpio_source}")

add_library(fxr_gpio_lines STATIC ${CMAKE_CURRENT_LIST_DIR}/${fxr_gpio_source} ${CMAKE_CURRENT_LIST_DIR}/gpio_error.cpp
                           ${CMAKE_CURRENT_LIST_DIR}/gpio_chip.cpp)
# drivers/panel/include: the Line the drivers name (fxr_panel/transport.hpp, header only);
# host/platform: result.hpp (header only), which its functions return (gpiod2_build has no
# fxr_platform to link).
target_include_directories(fxr_gpio_lines PUBLIC ${CMAKE_CURRENT_LIST_DIR} ${CMAKE_CURRENT_LIST_DIR}/../drivers/panel/include
                                                 ${CMAKE_CURRENT_LIST_DIR}/../../host/platform)
target_link_libraries(fxr_gpio_lines PUBLIC PkgConfig::LIBGPIOD PRIVATE fxr_warnings)
