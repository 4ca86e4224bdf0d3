# The panel drivers' bare-metal example: built by the top-level CMakeLists.txt on a Generic
# toolchain, with examples/bare_metal's start-up and linker script, linked as that one is without a
# C++ runtime (-nodefaultlibs): fxr::panel needs no exceptions, RTTI, heap or iostreams either.
set(_fxr_bare_metal ${CMAKE_CURRENT_SOURCE_DIR}/../bare_metal)
add_executable(fxr_bare_metal_panel main.cpp ${_fxr_bare_metal}/startup.cpp)
set_target_properties(fxr_bare_metal_panel PROPERTIES SUFFIX .elf LINK_DEPENDS ${_fxr_bare_metal}/cortex_m.ld)
target_include_directories(fxr_bare_metal_panel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../smallest)
target_compile_options(fxr_bare_metal_panel PRIVATE ${FXR_WARNING_FLAGS})
target_link_options(fxr_bare_metal_panel PRIVATE -nostartfiles -nodefaultlibs -T ${_fxr_bare_metal}/cortex_m.ld
                    -Wl,--gc-sections -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/fxr_bare_metal_panel.map)
target_link_libraries(fxr_bare_metal_panel PRIVATE fxr::panel fxr::core c gcc)
