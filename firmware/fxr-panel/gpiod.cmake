# libgpiod through pkg-config, and the GpioLines implementation for its API: gpio_lines_v1.cpp for
# 1.x (Debian 12, Raspberry Pi OS), gpio_lines_v2.cpp for 2.x (Debian 13). Defines the static library
# fxr_gpio_lines, which links fxr::bus (the Line the drivers name: <fxr_panel/transport.hpp>) and
# fxr_result (result.hpp, what its functions return), both header-only. Included by
# firmware/fxr-panel/CMakeLists.txt and by the libgpiod 2.x build test (tests/firmware/gpiod2_build),
# which points pkg-config at Debian 13's packages and defines the two for itself.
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
target_include_directories(fxr_gpio_lines PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(fxr_gpio_lines PUBLIC fxr::bus fxr_result PkgConfig::LIBGPIOD PRIVATE fxr_warnings)
