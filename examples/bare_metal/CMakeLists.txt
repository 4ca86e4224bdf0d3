# The bare-metal example: built by the top-level CMakeLists.txt on a Generic toolchain (Cortex-M0+
# or M3), with its own start-up code and linker script, linked without a C++ runtime as every
# bare-metal program here is (fxr_add_firmware, cmake/fxr_firmware.cmake: -nodefaultlibs, newlib's
# libc for memcpy/memset, libgcc for the 64-bit division helpers).
function(fxr_bare_metal_example name)
    fxr_add_firmware(${name} LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/cortex_m.ld SOURCES main.cpp startup.cpp
                     LIBRARIES fxr::core)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../smallest)
endfunction()

# The program a board runs: the teapot turning, each band to the display's data register.
fxr_bare_metal_example(fxr_bare_metal)
# The same for qemu (examples/bare_metal/README.md): its first frame written to teapot.ppm on the
# host over semihosting, then the run ends.
fxr_bare_metal_example(fxr_bare_metal_qemu)
target_compile_definitions(fxr_bare_metal_qemu PRIVATE FXR_EXAMPLE_SEMIHOSTING=1)
