# The bare-metal example: built by the top-level CMakeLists.txt on a Generic toolchain (Cortex-M0+
# or M3), linked without a C++ runtime (-nodefaultlibs: no exceptions, RTTI, heap or iostreams);
# newlib's libc for memcpy/memset, libgcc for the 64-bit division helpers.
add_executable(fxr_bare_metal main.cpp startup.cpp)
set_target_properties(fxr_bare_metal PROPERTIES SUFFIX .elf LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cortex_m.ld)
target_include_directories(fxr_bare_metal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../smallest)
target_compile_options(fxr_bare_metal PRIVATE ${FXR_WARNING_FLAGS})
target_link_options(fxr_bare_metal PRIVATE -nostartfiles -nodefaultlibs -T ${CMAKE_CURRENT_SOURCE_DIR}/cortex_m.ld
                    -Wl,--gc-sections -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/fxr_bare_metal.map)
target_link_libraries(fxr_bare_metal PRIVATE fxr::core c gcc)
