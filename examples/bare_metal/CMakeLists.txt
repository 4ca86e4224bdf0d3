# The bare-metal example: built by the top-level CMakeLists.txt on a Generic toolchain (Cortex-M0+
# or M3), linked without a C++ runtime (-nodefaultlibs: no exceptions, RTTI, heap or iostreams);
# newlib's libc for memcpy/memset, libgcc for the 64-bit division helpers.
function(fxr_bare_metal_example name)
    add_executable(${name} main.cpp startup.cpp)
    set_target_properties(${name} PROPERTIES SUFFIX .elf LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cortex_m.ld)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../smallest)
    target_compile_options(${name} PRIVATE ${FXR_WARNING_FLAGS})
    target_link_options(${name} PRIVATE -nostartfiles -nodefaultlibs -T ${CMAKE_CURRENT_SOURCE_DIR}/cortex_m.ld
                        -Wl,--gc-sections -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map)
    target_link_libraries(${name} PRIVATE fxr::core c gcc)
endfunction()

# The program a board runs: the teapot turning, each band to the display's data register.
fxr_bare_metal_example(fxr_bare_metal)
# The same for qemu (examples/bare_metal/README.md): its first frame written to teapot.ppm on the
# host over semihosting, then the run ends.
fxr_bare_metal_example(fxr_bare_metal_qemu)
target_compile_definitions(fxr_bare_metal_qemu PRIVATE FXR_EXAMPLE_SEMIHOSTING=1)
