# The bench's own pieces: the float twin against the core, the generated spheres, the RAM figures,
# the covered-pixel count and the ratio report.
add_executable(fxr_bench_tests
    float_renderer_test.cpp
    uv_sphere_test.cpp
    bench_frame_test.cpp
    ratio_reporter_test.cpp
)
fxr_test_flags(fxr_bench_tests)
target_link_libraries(fxr_bench_tests PRIVATE fxr_bench_support fxr_bench_report fxr_warnings GTest::gtest_main)
target_compile_definitions(fxr_bench_tests PRIVATE FXR_MODELS="${PROJECT_SOURCE_DIR}/tests/data/models")
gtest_discover_tests(fxr_bench_tests DISCOVERY_TIMEOUT 60)
