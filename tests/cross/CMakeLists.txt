# Cross builds and baked bodies (included from tests/CMakeLists.txt, host builds only). Each cross
# build is configured and built once, as a CTest fixture (cross_build.sh), and what it built then
# runs in tests of its own, side by side (cross_run.sh):
#   cross_build_arm64, cross_build_armhf   the core, fxr_frames and fxr-panel for Arm Linux (no host
#                                          programs: no GLM, no PNG, no bench), and on armhf fxr_core_tests
#   cross_armhf_core_tests_K               fxr_core_tests under qemu-user, in shards
#   cross_arm64_frames, cross_armhf_frames fxr_frames under qemu-user: every golden case and 200
#                                          random scenes, bit-identical to the host's lines
#   cross_build_m3, cross_m3_frames        the Cortex-M3 program under qemu-system-arm: its frames'
#                                          hashes against the host's
#   cross_m3_divisions                     its 64-bit division calls: none
#   cross_m3_panel_symbols                 the panel drivers as that build compiled them: no heap,
#                                          exceptions/RTTI or soft float
#   cross_m3_render_count                  bunny Gouraud counted under qemu (bench/arm_counts.sh
#                                          --check): no 64-bit division executed in render()
#   cross_build_m0plus, cross_m0plus_frames  the same program for the Cortex-M0+ at -Os (the core's
#                                          32-bit word forms, a bare-metal build's default), in the
#                                          one M0+ build that also makes what
#                                          core_integer_rule_cortex_m0plus checks and
#                                          example_bare_metal_qemu runs: its frames' hashes
#                                          against the host's
#   bake_cli, bake_names, Baked.* ...      `fxr bake`: the CLI, hostile names, and baked headers compiled in
# A missing cross compiler or qemu makes the cross tests FAIL with what to install, not pass.
if(CMAKE_CROSSCOMPILING)
    return()  # a cross build is what these tests make; it does not make them again
endif()

# The RGB565 frame of an `fxr render` PPM, hashed as the golden tests and the M3 program do.
add_executable(fxr_ppm_hash ppm_hash.cpp)
target_link_libraries(fxr_ppm_hash PRIVATE fxr_host fxr_test_support fxr_warnings)

# Bodies baked by this build's fxr, compiled into a test: teddy, the teapot and tsd00; and models
# with texture coordinates, materials, textures and vertex colours (tests/data/models/textured),
# some with bake's texture options. fxr_bake(NAME MODEL [OPTIONS...]) writes baked_NAME.hpp.
set(_fxr_baked_headers)
function(fxr_bake name model)
    set(_fxr_header ${CMAKE_CURRENT_BINARY_DIR}/baked_${name}.hpp)
    get_filename_component(_fxr_model_dir ${PROJECT_SOURCE_DIR}/tests/data/models/${model} DIRECTORY)
    file(GLOB _fxr_model_files ${_fxr_model_dir}/*.mtl ${_fxr_model_dir}/*.png ${_fxr_model_dir}/*.ppm)
    add_custom_command(
        OUTPUT ${_fxr_header}
        COMMAND fxr bake ${PROJECT_SOURCE_DIR}/tests/data/models/${model}.obj -o ${_fxr_header} --name ${name} ${ARGN}
        DEPENDS fxr ${PROJECT_SOURCE_DIR}/tests/data/models/${model}.obj ${_fxr_model_files}
        COMMENT "Baking ${model}.obj ${ARGN}")
    set(_fxr_baked_headers ${_fxr_baked_headers} ${_fxr_header} PARENT_SCOPE)
endfunction()
foreach(_fxr_model fer/teddy fer/teapot fer/tsd00)
    get_filename_component(_fxr_name ${_fxr_model} NAME)
    fxr_bake(${_fxr_name} ${_fxr_model})
endforeach()
fxr_bake(numbered_cube textured/numbered_cube)
fxr_bake(numbered_cube_bilinear_clamp textured/numbered_cube --sampling bilinear --wrap clamp)
fxr_bake(numbered_cube_small textured/numbered_cube --texture-size 16)
fxr_bake(numbered_cube_off textured/numbered_cube --textures off)
fxr_bake(checker_plane textured/checker_plane --sampling bilinear)
fxr_bake(uv_sphere textured/uv_sphere)
fxr_bake(ppm_texture textured/ppm_texture)
fxr_bake(tiny_texture textured/tiny_texture)
fxr_bake(three_materials textured/three_materials)
fxr_bake(cornell_box textured/cornell_box)
fxr_bake(cube_vertexcol textured/cube-vertexcol)
fxr_bake(smoothing_groups textured/smoothing-group-two-squares)
fxr_bake(spot textured/spot)
fxr_bake(spot_grid textured/spot --texture ${PROJECT_SOURCE_DIR}/tests/data/models/textured/spot_grid.png)
add_executable(fxr_bake_tests bake_test.cpp ${_fxr_baked_headers})
target_link_libraries(fxr_bake_tests PRIVATE fxr_host fxr_test_support fxr_warnings GTest::gtest_main)
target_include_directories(fxr_bake_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(fxr_bake_tests PRIVATE FXR_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
                                                   FXR_BAKED_DIR="${CMAKE_CURRENT_BINARY_DIR}")
fxr_test_flags(fxr_bake_tests)
fxr_gtest_chunks(fxr_bake_tests)
add_test(NAME bake_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bake_cli_test.sh $<TARGET_FILE:fxr>
                               ${PROJECT_SOURCE_DIR}/tests/data)
add_test(NAME bake_names COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bake_names_test.sh $<TARGET_FILE:fxr>
                                 ${PROJECT_SOURCE_DIR}/tests/data ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR}/include)

# Time limits: at least four times the longest of each test measured with a second suite running
# beside it on two cores (docs/testing.md: "How long the suite takes"): builds 89 s, runs 12 s.
set(_fxr_cross_dir ${CMAKE_BINARY_DIR}/cross)
set(_fxr_cross_env "CMAKE=${CMAKE_COMMAND}")
function(fxr_cross_fixture arch compiler qemu)
    find_program(_fxr_${arch}_compiler ${compiler})
    find_program(_fxr_${arch}_qemu ${qemu})
    if(NOT _fxr_${arch}_compiler OR NOT _fxr_${arch}_qemu)
        set(_fxr_missing "${compiler} or ${qemu} not found: run scripts/install-deps.sh as root, then re-run cmake")
        message(WARNING "${_fxr_missing} (the ${arch} cross tests will fail until then)")
        add_test(NAME cross_build_${arch} COMMAND ${CMAKE_COMMAND} -E echo "FAIL: ${_fxr_missing}")
        set_tests_properties(cross_build_${arch} PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL: ")
        return()
    endif()
    add_test(NAME cross_build_${arch}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cross_build.sh ${arch} ${PROJECT_SOURCE_DIR} ${_fxr_cross_dir}/${arch} ${ARGN})
    # Built with -j2 in one CTest processor, started before the short tests (COST; tests/CMakeLists.txt).
    set_tests_properties(cross_build_${arch} PROPERTIES FIXTURES_SETUP cross_${arch} ENVIRONMENT "${_fxr_cross_env}"
                         COST 1000 TIMEOUT ${FXR_CROSS_BUILD_TIMEOUT})
endfunction()
function(fxr_cross_run name arch timeout)
    add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cross_run.sh ${arch} ${PROJECT_SOURCE_DIR}
                                  ${_fxr_cross_dir}/${arch} ${ARGN})
    set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED cross_${arch} TIMEOUT ${timeout} COST 500)
endfunction()

set(FXR_CROSS_BUILD_TIMEOUT 600)  # 119 s alone at a load of 10; now beside another build
foreach(_fxr_arch_triplet_qemu IN ITEMS "arm64;aarch64-linux-gnu;qemu-aarch64" "armhf;arm-linux-gnueabihf;qemu-arm")
    list(GET _fxr_arch_triplet_qemu 0 _fxr_arch)
    list(GET _fxr_arch_triplet_qemu 1 _fxr_triplet)
    list(GET _fxr_arch_triplet_qemu 2 _fxr_qemu)
    fxr_cross_fixture(${_fxr_arch} ${_fxr_triplet}-g++ ${_fxr_qemu})
    if(_fxr_arch STREQUAL "armhf")  # the unit tests on the 32-bit CPU (cross_build.sh)
        foreach(_fxr_shard 0 1)
            fxr_cross_run(cross_${_fxr_arch}_core_tests_${_fxr_shard} ${_fxr_arch} 60 core_tests ${_fxr_shard} 2)
        endforeach()
    endif()
    fxr_cross_run(cross_${_fxr_arch}_frames ${_fxr_arch} 60 frames $<TARGET_FILE:fxr_frames>)
endforeach()
fxr_cross_fixture(m3 arm-none-eabi-g++ qemu-system-arm $<TARGET_FILE:fxr>)
fxr_cross_run(cross_m3_frames m3 60 frames $<TARGET_FILE:fxr> $<TARGET_FILE:fxr_ppm_hash>)
fxr_cross_run(cross_m3_divisions m3 60 divisions)
fxr_cross_run(cross_m3_panel_symbols m3 60 panel_symbols)
fxr_cross_fixture(m0plus arm-none-eabi-g++ qemu-system-arm $<TARGET_FILE:fxr>)
fxr_cross_run(cross_m0plus_frames m0plus 60 frames $<TARGET_FILE:fxr> $<TARGET_FILE:fxr_ppm_hash>)
# bench/arm_counts.sh's short form on the fixture's program: bunny Gouraud on the M3, counted under
# qemu (about 15 s): fails on any 64-bit division helper executed during render() (the dynamic
# count beside cross_m3_divisions' static one) and on a frame that is not the host's.
add_test(NAME cross_m3_render_count
         COMMAND bash ${PROJECT_SOURCE_DIR}/bench/arm_counts.sh --check --cpu m3 --elf ${_fxr_cross_dir}/m3/build/fxr-m3.elf
                 --body bunny --mode gouraud --fxr $<TARGET_FILE:fxr> --ppm-hash $<TARGET_FILE:fxr_ppm_hash>)
set_tests_properties(cross_m3_render_count PROPERTIES FIXTURES_REQUIRED cross_m3 TIMEOUT 300 COST 800)
# docs/boards.md's cross build for a board, configured as written there (a few seconds: the board's
# programs are built by cross_build_arm64 above, at -Og and without the CLI).
add_test(NAME cross_readme_arm64 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_cross_test.sh ${PROJECT_SOURCE_DIR}
                                         ${_fxr_cross_dir}/readme_arm64)
set_tests_properties(cross_readme_arm64 PROPERTIES ENVIRONMENT "${_fxr_cross_env}" TIMEOUT 120)
