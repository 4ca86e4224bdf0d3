# The panel drivers' bare-metal example: built by the top-level CMakeLists.txt on a Generic
# toolchain, with examples/bare_metal's start-up and linker script, linked as that one is without a
# C++ runtime (fxr_add_firmware): fxr::panel needs no exceptions, RTTI, heap or iostreams either.
set(_fxr_bare_metal ${CMAKE_CURRENT_SOURCE_DIR}/../bare_metal)
fxr_add_firmware(fxr_bare_metal_panel LINKER_SCRIPT ${_fxr_bare_metal}/cortex_m.ld
                 SOURCES main.cpp ${_fxr_bare_metal}/startup.cpp LIBRARIES fxr::panel fxr::core)
target_include_directories(fxr_bare_metal_panel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../smallest)
