cmake_minimum_required(VERSION 3.21)
project(fxr VERSION 0.2.0 DESCRIPTION "A fixed-point 3D renderer for small boards" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)

# Alone, or on a bare-metal toolchain (CMAKE_SYSTEM_NAME Generic), or inside another project
# (add_subdirectory, FetchContent): the core only. The programs, tests and bench need a hosted system.
# A bare-metal build optimises for size unless told otherwise (flash is the scarce resource there:
# docs/performance.md's size table, from examples/bare_metal/size_table.sh, has -O3's figures beside).
if(CMAKE_SYSTEM_NAME STREQUAL "Generic" AND PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE MinSizeRel CACHE STRING "Build type" FORCE)
endif()
set(_fxr_core_only_default OFF)
if(NOT PROJECT_IS_TOP_LEVEL OR CMAKE_SYSTEM_NAME STREQUAL "Generic")
    set(_fxr_core_only_default ON)
endif()
option(FXR_CORE_ONLY "Build only the core library (bare metal, or fxr inside another project)" ${_fxr_core_only_default})
option(FXR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FXR_WERROR "Treat warnings as errors" OFF)
option(FXR_FUZZ "Build only the core and the libFuzzer targets (needs clang)" OFF)
option(FXR_RECORD_LINK_INPUTS "Record every file each link reads in NAME.link.d (tests/deps)" OFF)
option(FXR_HOST_PROGRAMS "The host programs (fxr: PNG and the GLM reference), the bench and the examples; off for the Arm cross-check build" ON)
option(FXR_PANEL_DRIVERS "The ST7789 / ILI9341 drivers (fxr::panel, firmware/drivers/panel); fxr-panel needs them" ${PROJECT_IS_TOP_LEVEL})
option(FXR_BOARDS "The Cortex-M boards (firmware/boards: fxr::cortex_m, fxr::mps2_an385, fxr::lm3s6965), for firmware/'s bare-metal programs" OFF)
option(FXR_FLOAT_TWIN "The bench's float twin alone (fxr::float_twin, bench/float_twin.cmake), for firmware/fxr-m3's fxr-twin.elf" OFF)
option(FXR_INSTALL "Install the core's library and headers (and the panel drivers'), the CMake package and pkg-config file" ${PROJECT_IS_TOP_LEVEL})

if(FXR_RECORD_LINK_INPUTS)
    add_link_options("LINKER:--dependency-file=$<TARGET_PROPERTY:NAME>.link.d")
endif()
if(FXR_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
    # The ci preset compiles it at -Og -g1 (CMakePresets.json): GCC 12 with ASan + UBSan takes a
    # third less CPU than at -O1 for the host's files and half for the pipeline's templates
    # (info_command.cpp 11.5 s -> 7.5 s, src/frame/target_*.cpp 37 s -> 19 s), every sanitizer
    # check kept. A position-dependent executable: the sanitizers' 1.3 million relative
    # relocations (fxr) cost each start 55 ms as PIE, and the suite starts ~2,000 sanitized processes.
    add_link_options(-no-pie)
    # The rasteriser's paths inlined as the compiler sees fit (src/CMakeLists.txt): the pipeline's
    # templates compile in 11 s instead of 27 s each; the release build forces it.
    set(FXR_FORCED_INLINE OFF)
endif()
if(FXR_FUZZ)
    # Coverage instrumentation for everything, so that libFuzzer is guided by the core's branches.
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
    # What code without an OS is compiled with (before the core is added: it too), fxr_add_firmware,
    # fxr_bake_bodies.
    include(cmake/fxr_firmware.cmake)
endif()
add_subdirectory(src)  # fxr::core (and its install rules), fxr::measure; FXR_WARNING_FLAGS
add_subdirectory(firmware/drivers)  # fxr::panel (FXR_PANEL_DRIVERS), fxr::oled: the core's rules, so bare metal too
if(FXR_BOARDS)
    add_subdirectory(firmware/boards)
endif()
if(FXR_FLOAT_TWIN)
    include(bench/float_twin.cmake)
endif()

# The warnings for the project's own programs and tests (the core applies FXR_WARNING_FLAGS itself).
add_library(fxr_warnings INTERFACE)
target_compile_options(fxr_warnings INTERFACE ${FXR_WARNING_FLAGS})


if(FXR_FUZZ)
    add_subdirectory(host/platform)  # the CLI's value and scene-file parsers, the panel's settings
    add_subdirectory(tests/fuzz)
elseif(CMAKE_SYSTEM_NAME STREQUAL "Generic" AND PROJECT_IS_TOP_LEVEL)
    add_subdirectory(examples/bare_metal)  # the core and a whole bare-metal program
    if(FXR_PANEL_DRIVERS)
        add_subdirectory(examples/bare_metal_panel)  # the same with the panel drivers
    endif()
    # Given baked bodies and the boards, firmware/fxr-m3's program beside them (the suite's Cortex-M0+
    # build: the integer rule, the examples and the program's frames from one build of the core).
    if(FXR_BODY_HEADERS AND FXR_BOARDS)
        include(firmware/fxr-m3/fxr_m3_program.cmake)
    elseif(FXR_BODY_HEADERS)
        message(FATAL_ERROR "FXR_BODY_HEADERS given without FXR_BOARDS=ON: the program they are for "
                            "(firmware/fxr-m3) runs on a board of firmware/boards")
    endif()
elseif(NOT FXR_CORE_ONLY)
    add_subdirectory(host/platform)  # fxr_platform: what the CLI and the panel program share
    # The live windows (fxr view, fxr-panel --show-glass) need SDL2; without it the rest builds.
    if(NOT CMAKE_CROSSCOMPILING)
        find_package(SDL2 CONFIG QUIET)
    endif()
    if(TARGET SDL2::SDL2)
        add_subdirectory(host/window)
    else()
        message(STATUS "SDL2 not found: fxr view and fxr-panel --show-glass are left out "
                       "(Debian's libsdl2-dev; scripts/install-deps.sh installs it)")
    endif()
    if(FXR_HOST_PROGRAMS)
        add_subdirectory(host)
    endif()
    add_subdirectory(firmware/fxr-panel)  # fxr-panel; the bare-metal programs in firmware/ are projects of their own
    include(CTest)
    if(BUILD_TESTING)
        add_subdirectory(tests)
        if(FXR_HOST_PROGRAMS)
            add_subdirectory(examples)
        endif()
    endif()
    if(FXR_HOST_PROGRAMS)
        add_subdirectory(bench)
    endif()
endif()

# The Debian package (cpack -G DEB in a build directory): what cmake --install installs, the
# programs (fxr: render, compare, info, bake, view; fxr-panel), the core's headers and static
# library, the CMake package and fxr.pc; its run-time dependencies from the programs' links
# (dpkg-shlibdeps: libpng16-16, libgif7, libgpiod2). The libraries the programs load only when a
# command needs them (dlopen: OSMesa and GLU for fxr compare --reference opengl, SDL2 and Xlib for
# fxr view and fxr-panel --show-glass, where built; host/platform/shared_library.hpp), which
# dpkg-shlibdeps cannot see, are Recommends, not Depends: apt installs them by default, so that a
# plain install has every command, and --no-install-recommends leaves them out for a machine that
# only renders or bakes (a firmware project's build: OSMesa alone brings LLVM), where the command
# that needs one says which package to install.
if(FXR_INSTALL AND PROJECT_IS_TOP_LEVEL AND NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
    set(CPACK_GENERATOR DEB)
    set(CPACK_PACKAGE_NAME fxr)
    set(CPACK_PACKAGE_CONTACT "fxr developers <fxr@localhost>")
    set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
    set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # fxr_VERSION_ARCH.deb
    set(CPACK_DEBIAN_PACKAGE_SECTION devel)
    set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
    get_property(_fxr_recommends GLOBAL PROPERTY FXR_DEBIAN_RECOMMENDS)
    list(JOIN _fxr_recommends ", " CPACK_DEBIAN_PACKAGE_RECOMMENDS)
    set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
    include(CPack)
endif()
