find_package(GTest REQUIRED)
include(gtest_chunks.cmake)  # fxr_gtest_chunks: the gtest cases as CTest tests

# The tests' shared helpers (tests/support/): the test bodies (also in the float reference) and
# scenes, the golden cases, the accuracy bounds, the frame hash's text form, the panel tests' transports and glass images; the
# scripts' checks (cli_checks.sh) and the tree walk (tree_files.py) sit beside them.
add_library(fxr_test_support INTERFACE)
target_include_directories(fxr_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)

# Time limits: every limit is at least four times the longest time the test took with a second
# suite running beside it on two cores (docs/testing.md: "How long the suite takes"). Tests without one of
# their own get the ci test preset's 60 s (the longest of them took 12 s).
#
# Scheduling (ctest -j2): the tests that configure and build a tree of their own (the cross builds,
# fuzz_build, oled_build, the M0+ build, the consumers, oom, panel_gpiod2_build) compile with -j2 but take one CTest
# processor each, so that two of them, or one and the short tests, share the two cores: one build's
# configure step or last long file never leaves a core idle (with two processors each they ran one
# at a time). They and the other long tests (errors, cli) carry a COST, so they start first and
# the short gtest cases fill the end instead of a build alone.

# The tests' own code at -Og in a sanitizer build (a third of the compile time of -O1 for
# gtest-heavy files) and in the Arm cross builds (tests/cross: half of the -O3 of their Release, 2.4 s
# against 4.6 s for raster_test.cpp); the code under test (the libraries) keeps the build's flags.
# There too, a test program of several files has its gtest header precompiled once, not parsed by
# each file (not at -O3: GCC 12 then reports false -Warray-bounds in std::string through the PCH).
function(fxr_test_flags target)
    if(FXR_SANITIZE OR CMAKE_CROSSCOMPILING)
        target_compile_options(${target} PRIVATE -Og)
        get_target_property(_fxr_sources ${target} SOURCES)
        list(LENGTH _fxr_sources _fxr_source_count)
        if(_fxr_source_count GREATER 2)
            target_precompile_headers(${target} PRIVATE <gtest/gtest.h>)
        endif()
    endif()
endfunction()

# The unit tests of the core's stages: the core and the platform library alone, so that the Arm
# cross builds run them too (tests/cross).
add_executable(fxr_core_tests
    unit/fixed_test.cpp
    unit/normalize_test.cpp
    unit/directional_phong_test.cpp
    unit/decimal_test.cpp
    unit/obj_parse_test.cpp
    unit/mtl_parse_test.cpp
    unit/surface_body_test.cpp
    unit/texture_sampling_test.cpp
    unit/polygon_test.cpp
    unit/weld_test.cpp
    unit/winding_test.cpp
    unit/edges_test.cpp
    unit/place_test.cpp
    unit/normals_test.cpp
    unit/body_test.cpp
    unit/trig_test.cpp
    unit/orbit_test.cpp
    unit/camera_test.cpp
    unit/light_test.cpp
    unit/light_model_test.cpp
    unit/power_test.cpp
    unit/color_test.cpp
    unit/raster_test.cpp
    unit/line_test.cpp
    unit/clip_test.cpp
    unit/arrange_test.cpp
    unit/minimax_test.cpp
    unit/wide_multiply_test.cpp
    unit/result_test.cpp
)
# These check the fixed-point helpers, the decimal reader and the placement against exact
# 128-bit arithmetic, which 32-bit compilers lack. There the core's own paths are checked end to
# end: the golden frames must come out bit-identical (tests/cross).
if(CMAKE_SIZEOF_VOID_P EQUAL 4)
    get_target_property(_fxr_test_sources fxr_core_tests SOURCES)
    list(REMOVE_ITEM _fxr_test_sources unit/fixed_test.cpp unit/decimal_test.cpp unit/place_test.cpp)
    set_property(TARGET fxr_core_tests PROPERTY SOURCES ${_fxr_test_sources})
endif()
target_link_libraries(fxr_core_tests PRIVATE fxr_platform fxr::internals fxr_test_support fxr_warnings GTest::gtest_main)
target_compile_definitions(fxr_core_tests PRIVATE FXR_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
fxr_test_flags(fxr_core_tests)

# The frames every CPU must draw bit for bit (the golden cases, random scenes), one line each.
add_executable(fxr_frames cross/frames.cpp)
target_link_libraries(fxr_frames PRIVATE fxr_platform fxr_test_support fxr_warnings)

if(CMAKE_CROSSCOMPILING)
    return()  # a cross build (tests/cross) builds the two above and runs them under qemu itself
endif()
fxr_gtest_chunks(fxr_core_tests)
if(NOT FXR_HOST_PROGRAMS)
    return()
endif()

# The integration tests, through the host library (the CLI's commands, the float reference);
# compare_test reads fxr compare's JSON back.
find_package(nlohmann_json 3 REQUIRED)
add_executable(fxr_tests
    unit/public_api_test.cpp
    unit/storage_test.cpp
    unit/gray4_target_test.cpp
    unit/reference_test.cpp
    unit/reference_surface_test.cpp
    unit/panel_labels_test.cpp
    unit/shared_library_test.cpp
    integration/cull_test.cpp
    integration/holes_test.cpp
    integration/winding_test.cpp
    integration/golden_test.cpp
    integration/models_test.cpp
    integration/image_io_test.cpp
    integration/compare_test.cpp
    integration/opengl_compare_test.cpp
    integration/accuracy_test.cpp
    integration/accuracy_textures_test.cpp
    integration/lighting_accuracy_test.cpp
    integration/random_scenes_test.cpp
    integration/clip_test.cpp
    integration/scene_test.cpp
    integration/shared_edges_test.cpp
    integration/surface_render_test.cpp
)
target_link_libraries(fxr_tests PRIVATE fxr_host fxr::internals nlohmann_json::nlohmann_json fxr_test_support fxr_warnings
                                        GTest::gtest_main)
target_compile_definitions(fxr_tests PRIVATE FXR_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             FXR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
if(TARGET fxr_view_state)  # SDL2 found: fxr view's controls
    target_sources(fxr_tests PRIVATE unit/view_state_test.cpp)
    target_link_libraries(fxr_tests PRIVATE fxr_view_state)
endif()
fxr_test_flags(fxr_tests)
fxr_gtest_chunks(fxr_tests)

# The host's own frames, against the golden hashes (the cross tests compare the Arm ones with them).
add_test(NAME frames COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cross/frames_test.sh $<TARGET_FILE:fxr_frames>
                             ${PROJECT_SOURCE_DIR})
add_subdirectory(bench)

# The CLI as a user runs it: exit codes, messages, files written or not.
# Every public header below C++20 stops at config.hpp's guard, and compiles alone as C++20.
add_test(NAME cxx20_guard COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cxx20_guard_test.sh ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR}/include)
# A target of your own lacking a member the pipeline needs fails at the call, naming it (fxr::Target).
add_test(NAME target_concept COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/target_concept_test.sh ${CMAKE_CXX_COMPILER}
                                     ${PROJECT_SOURCE_DIR}/include)
# The library's FXR_LIBRARY_CONFIG, as fxr::core passes it to a program (src/CMakeLists.txt).
set(_fxr_library_config "$<FILTER:$<TARGET_PROPERTY:fxr_core,INTERFACE_COMPILE_DEFINITIONS>,INCLUDE,^FXR_LIBRARY_CONFIG=>")
add_test(NAME config_mismatch COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/config_mismatch_test.sh ${CMAKE_CXX_COMPILER}
                                      ${PROJECT_SOURCE_DIR}/include "$<REMOVE_DUPLICATES:${_fxr_library_config}>")
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:fxr> ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(cli PROPERTIES COST 900)
add_test(NAME errors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/errors_test.sh $<TARGET_FILE:fxr> ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(errors PROPERTIES TIMEOUT 300 COST 900)  # 47 s beside a second suite, 75 s beside builds at load 10
# fxr and fxr-panel start without OSMesa, GLU, SDL2 and Xlib, and load them only when a command
# needs them (tests/deps/lazy_libraries_test.sh; the third argument: the build has the OpenGL reference).
add_test(NAME lazy_libraries
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deps/lazy_libraries_test.sh $<TARGET_FILE:fxr>
                 $<TARGET_FILE:fxr-panel>
                 $<IN_LIST:FXR_HAVE_OSMESA=1,$<TARGET_PROPERTY:fxr_host,INTERFACE_COMPILE_DEFINITIONS>>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME scene_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scene_cli_test.sh $<TARGET_FILE:fxr> ${CMAKE_CURRENT_SOURCE_DIR}/data)
include(integer_rule.cmake)

# A model larger than the memory: the loader, built without sanitizers, under setrlimit (tests/oom).
add_test(NAME oom COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/oom/oom_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/oom)
set_tests_properties(oom PROPERTIES ENVIRONMENT "CMAKE=${CMAKE_COMMAND}" COST 900 TIMEOUT 120)

# Fuzzing (libFuzzer, clang, ASan + UBSan): the targets built once (a fixture), each run on its
# seed corpus (tests/fuzz/README.md): the OBJ reader and the pipeline for FXR_FUZZ_SECONDS, the
# MTL reader and the smaller parsers, planner and emulator for FXR_FUZZ_SHORT_SECONDS (the README's
# long runs: bench/README.md).
set(FXR_FUZZ_SECONDS 10 CACHE STRING "Seconds the OBJ reader's and the pipeline's fuzz targets run in the suite")
set(FXR_FUZZ_SHORT_SECONDS 5 CACHE STRING "Seconds each other fuzz target runs in the suite")
add_test(NAME fuzz_build COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run.sh build ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/fuzz)
set_tests_properties(fuzz_build PROPERTIES FIXTURES_SETUP fuzz ENVIRONMENT "CMAKE=${CMAKE_COMMAND}" COST 1000
                     TIMEOUT 200)
foreach(_fxr_target obj_parse mtl_parse pipeline scene_file panel_config decimal changed_spans panel_emulator)
    set(_fxr_seconds ${FXR_FUZZ_SHORT_SECONDS})
    if(_fxr_target STREQUAL "obj_parse" OR _fxr_target STREQUAL "pipeline")
        set(_fxr_seconds ${FXR_FUZZ_SECONDS})
    endif()
    add_test(NAME fuzz_${_fxr_target}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run.sh run ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/fuzz
                     ${_fxr_target} ${_fxr_seconds})
    set_tests_properties(fuzz_${_fxr_target} PROPERTIES FIXTURES_REQUIRED fuzz COST 500 TIMEOUT 60)
endforeach()

# Cross builds (Arm Linux under qemu-user, the bare-metal Cortex-M3 under qemu-system-arm) and
# `fxr bake`: see cross/CMakeLists.txt.
add_subdirectory(cross)

# The board firmware fxr-panel: see firmware/fxr-panel/CMakeLists.txt.
add_subdirectory(firmware)

# fxr view, fxr-panel --show-glass under Xvfb, fxr render --turntable: see view/CMakeLists.txt.
add_subdirectory(view)

# The SSD0323 OLED driver and the LM3S6965 program: see oled/CMakeLists.txt.
add_subdirectory(oled)

# Every header, library and program the builds above used comes from a package that
# scripts/install-deps.sh names (or one it pulls in): runs after the builds it reads.
set(_fxr_deps_builds ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/cross/arm64/build ${CMAKE_BINARY_DIR}/cross/armhf/build
                     ${CMAKE_BINARY_DIR}/cross/m3/build ${CMAKE_BINARY_DIR}/cross/m0plus/build ${CMAKE_BINARY_DIR}/fuzz/build
                     ${CMAKE_BINARY_DIR}/oled/build)
add_test(NAME deps_named COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deps/check_deps.sh ${PROJECT_SOURCE_DIR} ${_fxr_deps_builds})
set_tests_properties(deps_named PROPERTIES FIXTURES_REQUIRED "cross_arm64;cross_armhf;cross_m3;cross_m0plus;fuzz;oled" TIMEOUT 60)

# The examples (examples/): run as a user runs them, and the custom target through the templates.
add_test(NAME examples COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/examples/examples_test.sh $<TARGET_FILE:fxr>
                               $<TARGET_FILE_DIR:example_smallest> ${PROJECT_SOURCE_DIR})
# examples/bare_metal under qemu, as its README runs it: the suite's M0+ build (cross_build_m0plus) made the ELF.
add_test(NAME example_bare_metal_qemu
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/bare_metal_qemu_test.sh
                 ${CMAKE_BINARY_DIR}/cross/m0plus/build/examples/bare_metal/fxr_bare_metal_qemu.elf $<TARGET_FILE:fxr>
                 ${PROJECT_SOURCE_DIR}/tests/data)
set_tests_properties(example_bare_metal_qemu PROPERTIES FIXTURES_REQUIRED cross_m0plus TIMEOUT 180)
add_executable(fxr_example_tests examples/mono_pages_target_test.cpp)
# The example's target and its pipeline, as examples/CMakeLists.txt compiles them for the example.
target_link_libraries(fxr_example_tests PRIVATE example_mono_pages_target fxr_warnings GTest::gtest_main)
target_include_directories(fxr_example_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples/smallest)
fxr_test_flags(fxr_example_tests)
fxr_gtest_chunks(fxr_example_tests)

# fxr as other projects take it (tests/consumers/): find_package against a prefix this build installs
# (and pkg-config), the same against this build's Debian package (cpack -G DEB), add_subdirectory (a Gouraud-only configuration) and FetchContent from the path.
# The installed library is this build's: a sanitizer build's consumer compiles with the sanitizers.
# Debug: what is tested is how a project takes fxr, not its speed (FetchContent's core at -O0 builds
# in 11 s, at -O3 with the sanitizers in 58 s).
set(_fxr_consumer_flags "")
if(FXR_SANITIZE)
    set(_fxr_consumer_flags "-fsanitize=address,undefined")
endif()
# Every ```cpp block of the README and docs/ compiles as written; one with main() links with this
# build's library and runs (tests/docs/snippets_test.sh).
add_test(NAME doc_snippets COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/snippets_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:fxr>
                                   $<TARGET_FILE:fxr_core> ${CMAKE_CXX_COMPILER} -O1 ${_fxr_consumer_flags})
# Every repository path a tracked file names exists (tests/docs/paths_test.sh): a moved or renamed
# file leaves no stale reference behind in comments, docs or scripts.
add_test(NAME doc_paths COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/paths_test.sh ${PROJECT_SOURCE_DIR})
find_package(Python3 REQUIRED COMPONENTS Interpreter)  # the checks of the tree below
# No folder uses another that docs/architecture.md's layers do not allow (tests/layers_test.py).
add_test(NAME layers COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.py ${PROJECT_SOURCE_DIR})
# Every C++ source as .clang-format writes it (tests/format_test.sh, Debian's clang-format-14).
add_test(NAME format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format_test.sh ${PROJECT_SOURCE_DIR})
# Every relative link of the Markdown files leads to a file, and an anchor to a heading of it
# (tests/docs/links_test.py): the README's pages moved to docs/ keep their links.
add_test(NAME doc_links COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/links_test.py ${PROJECT_SOURCE_DIR})
foreach(_fxr_kind find_package deb add_subdirectory fetch_content)
    add_test(NAME consumer_${_fxr_kind}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumers/consumer_test.sh ${_fxr_kind} ${PROJECT_SOURCE_DIR}
                     ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/consumers/${_fxr_kind} $<TARGET_FILE:fxr>
                     -DCMAKE_BUILD_TYPE=Debug)
    set_tests_properties(consumer_${_fxr_kind} PROPERTIES ENVIRONMENT "CMAKE=${CMAKE_COMMAND};CPACK=${CMAKE_CPACK_COMMAND};CXX_FLAGS=${_fxr_consumer_flags}"
                         COST 900 TIMEOUT 120)
endforeach()
