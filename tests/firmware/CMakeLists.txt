# Tests of the board firmware: the drivers on the panel emulator, their byte stream against the
# datasheets, bands straight from the core to the panel, changed spans, settings, the spidev/gpiod
# errors that need no hardware, the CLI, and the libgpiod 2.x build.
add_executable(fxr_panel_tests
    band_stream_test.cpp
    byte_stream_test.cpp
    emulator_stream_test.cpp
    init_sequence_test.cpp
    failing_transport_test.cpp
    config_test.cpp
    changed_spans_test.cpp
    spidev_test.cpp
    gpio_chip_test.cpp
)
target_link_libraries(fxr_panel_tests PRIVATE fxr_panel_lib fxr_test_support fxr_warnings GTest::gtest_main)
target_compile_definitions(fxr_panel_tests PRIVATE FXR_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
fxr_test_flags(fxr_panel_tests)
fxr_gtest_chunks(fxr_panel_tests)

add_test(NAME panel_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/panel_cli_test.sh $<TARGET_FILE:fxr-panel>
                                $<TARGET_FILE:fxr> ${PROJECT_SOURCE_DIR}/tests/data)
add_test(NAME panel_gpiod2_build COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gpiod2_build_test.sh ${PROJECT_SOURCE_DIR}
                                         ${CMAKE_CURRENT_BINARY_DIR}/gpiod2_build ${CMAKE_CXX_COMPILER})
set_tests_properties(panel_gpiod2_build PROPERTIES TIMEOUT 120 COST 900)  # started early: tests/CMakeLists.txt

add_test(NAME panel_links COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/panel_links_test.sh $<TARGET_FILE:fxr-panel> ${CMAKE_BINARY_DIR})
