# The SSD0323 OLED and the LM3S6965 program (firmware/drivers/oled/, firmware/fxr-oled/):
#   fxr_oled_tests   the driver, its changed spans and the band sender on a recording transport
#   oled_build       the program, baked and built once (a fixture; firmware/fxr-oled/build_oled.sh)
#   oled_qemu        the program on qemu-system-arm -M lm3s6965evb: QMP screendumps of the OLED
#                    model equal `fxr render --pixels gray4` in every pixel; RAM and flash fit
add_executable(fxr_oled_tests ssd0323_test.cpp)
target_link_libraries(fxr_oled_tests PRIVATE fxr::oled fxr_warnings GTest::gtest_main)
fxr_test_flags(fxr_oled_tests)
fxr_gtest_chunks(fxr_oled_tests)

# QMP's screendump, the pixel comparison (oled_test.sh's host side) and the dump as PNG.
add_executable(fxr_oled_check oled_check.cpp)
target_link_libraries(fxr_oled_check PRIVATE fxr_host fxr_warnings)
target_include_directories(fxr_oled_check PRIVATE ${PROJECT_SOURCE_DIR}/firmware/fxr-panel)  # unique_fd.hpp

set(_fxr_oled_dir ${CMAKE_BINARY_DIR}/oled)
find_program(_fxr_oled_compiler arm-none-eabi-g++)
find_program(_fxr_oled_qemu qemu-system-arm)
if(NOT _fxr_oled_compiler OR NOT _fxr_oled_qemu)
    set(_fxr_missing "arm-none-eabi-g++ or qemu-system-arm not found: run scripts/install-deps.sh as root, then re-run cmake")
    message(WARNING "${_fxr_missing} (the OLED tests will fail until then)")
    add_test(NAME oled_build COMMAND ${CMAKE_COMMAND} -E echo "FAIL: ${_fxr_missing}")
    set_tests_properties(oled_build PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL: ")
    return()
endif()
# Time limits: four times the longest measured beside a second suite (build 40 s, run 3 s). The
# program at -Og without the forced inlining, as the M3 frames' check builds its program
# (tests/cross/cross_build.sh): the pixels depend on neither; count_oled.sh counts the -O3 build.
add_test(NAME oled_build COMMAND bash ${PROJECT_SOURCE_DIR}/firmware/fxr-oled/build_oled.sh $<TARGET_FILE:fxr>
                                 ${_fxr_oled_dir}/build)
set_tests_properties(oled_build PROPERTIES FIXTURES_SETUP oled ENVIRONMENT "CMAKE=${CMAKE_COMMAND};FXR_RELEASE_FLAGS=-Og -DNDEBUG;FXR_FORCED_INLINE=OFF" COST 1000
                     TIMEOUT 200)
add_test(NAME oled_qemu COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/oled_test.sh ${PROJECT_SOURCE_DIR} ${_fxr_oled_dir}/build
                                $<TARGET_FILE:fxr> $<TARGET_FILE:fxr_oled_check> ${_fxr_oled_dir}/run)
set_tests_properties(oled_qemu PROPERTIES FIXTURES_REQUIRED oled TIMEOUT 60)
