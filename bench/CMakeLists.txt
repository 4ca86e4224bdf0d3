find_package(benchmark REQUIRED)

add_executable(fxr_bench render_bench.cpp)
target_link_libraries(fxr_bench PRIVATE fxr_host fxr_warnings benchmark::benchmark)
target_compile_definitions(fxr_bench PRIVATE FXR_MODELS="${PROJECT_SOURCE_DIR}/tests/data/models")
