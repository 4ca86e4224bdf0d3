# fxr_gtest_chunks(TARGET): TARGET's gtest cases as CTest tests of up to 8 cases of one suite each
# ("Suite:K/N"), run in one process per test instead of one per case: a sanitized test process
# takes some 0.1 s to start (ASan and UBSan's start-up, the dynamic loader), and the suite had
# ~1,100 cases. Listed after each build (TARGET --gtest_list_tests, as gtest_discover_tests lists);
# a chunk's output names each case that failed. A skipped case (GTEST_SKIP) passes its chunk, and
# says so in the chunk's output.
set(_fxr_gtest_chunks_script ${CMAKE_CURRENT_LIST_DIR}/gtest_chunks_list.cmake)
function(fxr_gtest_chunks target)
    set(_fxr_tests_file ${CMAKE_CURRENT_BINARY_DIR}/${target}_chunks.cmake)
    set(_fxr_include_file ${CMAKE_CURRENT_BINARY_DIR}/${target}_chunks_include.cmake)
    add_custom_command(TARGET ${target} POST_BUILD
        COMMAND ${CMAKE_COMMAND} -D "EXECUTABLE=$<TARGET_FILE:${target}>" -D "OUTPUT=${_fxr_tests_file}"
                -D "WORKING_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}" -D "PREFIX=${target}" -P ${_fxr_gtest_chunks_script}
        VERBATIM)
    file(WRITE ${_fxr_include_file}
         "if(EXISTS \"${_fxr_tests_file}\")\n  include(\"${_fxr_tests_file}\")\n"
         "else()\n  add_test(${target}_NOT_BUILT ${target}_NOT_BUILT)\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_fxr_include_file})
endfunction()
