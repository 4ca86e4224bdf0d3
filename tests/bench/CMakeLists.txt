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
fxr_gtest_chunks(fxr_bench_tests)

# The twin's body baked by fxr_bake_twin (as bench/arm_counts.sh bakes it for the Cortex-M
# programs), compiled in: the same floats as the host's twin body.
set(_fxr_twin_header ${CMAKE_CURRENT_BINARY_DIR}/baked_twin/teddy.h)
add_custom_command(
    OUTPUT ${_fxr_twin_header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/baked_twin
    COMMAND fxr_bake_twin ${PROJECT_SOURCE_DIR}/tests/data/models/fer/teddy.obj ${_fxr_twin_header} teddy
    DEPENDS fxr_bake_twin ${PROJECT_SOURCE_DIR}/tests/data/models/fer/teddy.obj
    COMMENT "Baking the twin's teddy")
target_sources(fxr_bench_tests PRIVATE baked_twin_test.cpp ${_fxr_twin_header})
target_include_directories(fxr_bench_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
