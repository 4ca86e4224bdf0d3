# Cross builds and baked bodies (included from tests/CMakeLists.txt, host builds only):
#   cross_linux_arm64, cross_linux_armhf  the whole project built for Arm Linux, its core tests,
#                                         golden frames and fxr render run under qemu-user and
#                                         compared with the host's (linux_arm_test.sh)
#   cross_cortex_m3                       the bare-metal Cortex-M3 program under qemu-system-arm:
#                                         its frames' hashes against the host's (m3_test.sh)
#   bake_cli, BakedBody.* ...             `fxr bake`: the CLI, and a baked header compiled in
# A missing cross compiler or qemu makes the cross tests FAIL with what to install, not pass.
if(CMAKE_CROSSCOMPILING)
    return()  # a cross build is what these tests make; it does not make them again
endif()

# The RGB565 frame of an `fxr render` PPM, hashed as the golden tests and the M3 program do.
add_executable(fxr_ppm_hash ppm_hash.cpp)
target_link_libraries(fxr_ppm_hash PRIVATE fxr_host fxr_warnings)
target_include_directories(fxr_ppm_hash PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../integration)

# Bodies baked by this build's fxr, compiled into a test: teddy, the teapot and tsd00.
set(_fxr_baked_headers)
foreach(_fxr_model fer/teddy fer/teapot fer/tsd00)
    get_filename_component(_fxr_name ${_fxr_model} NAME)
    set(_fxr_header ${CMAKE_CURRENT_BINARY_DIR}/baked_${_fxr_name}.hpp)
    add_custom_command(
        OUTPUT ${_fxr_header}
        COMMAND fxr bake ${PROJECT_SOURCE_DIR}/tests/data/models/${_fxr_model}.obj -o ${_fxr_header} --name ${_fxr_name}
        DEPENDS fxr ${PROJECT_SOURCE_DIR}/tests/data/models/${_fxr_model}.obj
        COMMENT "Baking ${_fxr_model}.obj")
    list(APPEND _fxr_baked_headers ${_fxr_header})
endforeach()
add_executable(fxr_bake_tests bake_test.cpp ${_fxr_baked_headers})
target_link_libraries(fxr_bake_tests PRIVATE fxr_host fxr_warnings GTest::gtest_main)
target_include_directories(fxr_bake_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../integration)
target_compile_definitions(fxr_bake_tests PRIVATE FXR_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(fxr_bake_tests DISCOVERY_TIMEOUT 60)
add_test(NAME bake_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bake_cli_test.sh $<TARGET_FILE:fxr>
                               ${PROJECT_SOURCE_DIR}/tests/data)

# Each cross test configures and builds a project of its own with -j2 (about a minute on two
# cores), then runs it under qemu on one: each claims one processor from CTest, so that one test's
# emulation overlaps another's build.
set(_fxr_cross_dir ${CMAKE_BINARY_DIR}/cross)
function(fxr_cross_test name compiler qemu)
    find_program(_fxr_${name}_compiler ${compiler})
    find_program(_fxr_${name}_qemu ${qemu})
    if(_fxr_${name}_compiler AND _fxr_${name}_qemu)
        add_test(NAME ${name} COMMAND ${ARGN})
        set_tests_properties(${name} PROPERTIES ENVIRONMENT "CMAKE=${CMAKE_COMMAND}" TIMEOUT 900 PROCESSORS 1)
    else()
        set(_fxr_missing "${compiler} or ${qemu} not found: run scripts/install-deps.sh as root, then re-run cmake")
        message(WARNING "${_fxr_missing} (${name} will fail until then)")
        add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "FAIL: ${_fxr_missing}")
        set_tests_properties(${name} PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL: ")
    endif()
endfunction()

foreach(_fxr_arch_triplet_qemu IN ITEMS "arm64;aarch64-linux-gnu;qemu-aarch64" "armhf;arm-linux-gnueabihf;qemu-arm")
    list(GET _fxr_arch_triplet_qemu 0 _fxr_arch)
    list(GET _fxr_arch_triplet_qemu 1 _fxr_triplet)
    list(GET _fxr_arch_triplet_qemu 2 _fxr_qemu)
    fxr_cross_test(cross_linux_${_fxr_arch} ${_fxr_triplet}-g++ ${_fxr_qemu}
                   bash ${CMAKE_CURRENT_SOURCE_DIR}/linux_arm_test.sh ${_fxr_arch} ${PROJECT_SOURCE_DIR}
                   ${_fxr_cross_dir}/${_fxr_arch} $<TARGET_FILE:fxr>)
endforeach()
fxr_cross_test(cross_cortex_m3 arm-none-eabi-g++ qemu-system-arm
               bash ${CMAKE_CURRENT_SOURCE_DIR}/m3_test.sh ${PROJECT_SOURCE_DIR} ${_fxr_cross_dir}/m3
               $<TARGET_FILE:fxr> $<TARGET_FILE:fxr_ppm_hash>)
