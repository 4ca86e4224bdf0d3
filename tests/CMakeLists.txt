find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(fxr_unit_tests
    unit/decimal_test.cpp
    unit/obj_parse_test.cpp
)
target_link_libraries(fxr_unit_tests PRIVATE fxr::core fxr_warnings GTest::gtest_main)
target_compile_definitions(fxr_unit_tests PRIVATE FXR_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(fxr_unit_tests DISCOVERY_TIMEOUT 60)
