find_package(benchmark REQUIRED)

include(float_twin.cmake)  # fxr_float_twin

# The float twin, the bench's bodies and cases: shared by the bench, the instruction counter and
# the tests (tests/bench).
add_library(fxr_bench_support STATIC
    float_body.cpp
    uv_sphere.cpp
    bench_body.cpp
    bench_frame.cpp
)
target_include_directories(fxr_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fxr_bench_support PUBLIC fxr_float_twin fxr_host PRIVATE fxr_warnings)
# As a float build for an MCU is compiled: sqrtf and lrintf become single instructions.
target_compile_options(fxr_bench_support PRIVATE -fno-math-errno)

# The twin's body as a header for firmware/fxr-m3's twin program (bench/arm_counts.sh bakes it).
add_executable(fxr_bake_twin bake_twin_body.cpp)
target_link_libraries(fxr_bake_twin PRIVATE fxr_bench_support fxr_warnings)

# The console report with the ratios of one run.
add_library(fxr_bench_report STATIC ratio_reporter.cpp)
target_include_directories(fxr_bench_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fxr_bench_report PUBLIC benchmark::benchmark PRIVATE fxr_warnings)

# The benchmarks themselves: not in a sanitizer build (its timings would mean nothing; the support
# library above and its tests, tests/bench, are built there).
if(FXR_SANITIZE)
    return()
endif()

# Google Benchmark: time per frame of the core, the twin and the GLM reference, and their ratios.
add_executable(fxr_bench render_bench.cpp)
target_link_libraries(fxr_bench PRIVATE fxr_bench_support fxr_bench_report fxr_warnings)
target_compile_definitions(fxr_bench PRIVATE FXR_MODELS="${PROJECT_SOURCE_DIR}/tests/data/models")

# Frames for callgrind (count_instructions.sh): each case once, its instructions dumped apart. It
# needs valgrind's client-request header (package valgrind); without it only this target is left out.
find_path(FXR_CALLGRIND_INCLUDE_DIR valgrind/callgrind.h)
if(FXR_CALLGRIND_INCLUDE_DIR)
    add_executable(fxr_count_frames count_frames.cpp)
    target_include_directories(fxr_count_frames PRIVATE ${FXR_CALLGRIND_INCLUDE_DIR})
    target_link_libraries(fxr_count_frames PRIVATE fxr_bench_support fxr_warnings)
    target_compile_definitions(fxr_count_frames PRIVATE FXR_MODELS="${PROJECT_SOURCE_DIR}/tests/data/models")
else()
    message(STATUS "valgrind/callgrind.h not found: fxr_count_frames (bench/count_instructions.sh) not built")
endif()

# Google Benchmark of the body preparation against tinyobjloader, the well-known OBJ loader
# (Debian's libtinyobjloader-dev), on a 2 M-triangle sphere; without the package only this target
# is left out.
find_package(tinyobjloader QUIET)
if(tinyobjloader_FOUND)
    add_executable(fxr_prepare_bench prepare_bench.cpp)
    target_link_libraries(fxr_prepare_bench PRIVATE fxr_bench_support tinyobjloader::tinyobjloader benchmark::benchmark
                                                    fxr_warnings)
else()
    message(STATUS "tinyobjloader not found: fxr_prepare_bench not built (Debian's libtinyobjloader-dev)")
endif()

# Google Benchmark of the specular power alone (src/light/power.hpp is header-only).
add_executable(fxr_power_bench power_bench.cpp)
target_link_libraries(fxr_power_bench PRIVATE fxr::internals benchmark::benchmark fxr_warnings)
