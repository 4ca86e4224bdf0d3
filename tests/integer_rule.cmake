# The integer rule on the real target: fxr_core cross-built for an FPU-less Cortex-M0+ must not need
# soft-float helpers, the heap or the exception/RTTI runtime (see check_core_symbols.sh), and the
# checker itself must catch such symbols (check_core_symbols_selftest.sh).
# Included from tests/CMakeLists.txt. A missing cross toolchain makes both tests FAIL, not pass.

cmake_path(GET CMAKE_CURRENT_LIST_DIR PARENT_PATH _fxr_source_dir)
set(_fxr_m0_dir ${CMAKE_BINARY_DIR}/core-m0plus)
find_program(FXR_ARM_NONE_EABI_GXX arm-none-eabi-g++)

if(FXR_ARM_NONE_EABI_GXX)
    # Without the forced inlining: a float operation in any function the pipeline reaches stays a
    # helper call even where forcing it inline would have folded it away, so the check is the
    # stricter for it (and the pipeline's three files compile in a third of the time).
    set(_fxr_m0_args -DFXR_FORCED_INLINE=OFF)
    if(FXR_WERROR)
        list(APPEND _fxr_m0_args -DFXR_WERROR=ON)  # same warning policy as the host build
    endif()
    if(FXR_RECORD_LINK_INPUTS)
        list(APPEND _fxr_m0_args -DFXR_RECORD_LINK_INPUTS=ON)  # tests/deps reads its build
    endif()
    add_test(NAME core_integer_rule_cortex_m0plus
             COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_core_symbols.sh
                     ${_fxr_source_dir} ${_fxr_m0_dir}/build ${_fxr_m0_args})
    add_test(NAME core_integer_rule_selftest
             COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_core_symbols_selftest.sh ${_fxr_m0_dir}/selftest)
    # Configure the cross build with this project's cmake, not whichever is first on PATH.
    # Also the fixture of tests/deps, which reads its build; -j2 inside one CTest processor, started
    # early (tests/CMakeLists.txt: scheduling).
    set_tests_properties(core_integer_rule_cortex_m0plus PROPERTIES FIXTURES_SETUP core_m0plus COST 800
                         ENVIRONMENT "CMAKE=${CMAKE_COMMAND}" TIMEOUT 120)
else()
    set(_fxr_m0_missing "arm-none-eabi-g++ not found: install gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-dev, then re-run cmake")
    message(WARNING "${_fxr_m0_missing} (the integer-rule tests will fail until then)")
    foreach(_fxr_test core_integer_rule_cortex_m0plus core_integer_rule_selftest)
        add_test(NAME ${_fxr_test} COMMAND ${CMAKE_COMMAND} -E echo "FAIL: ${_fxr_m0_missing}")
        set_tests_properties(${_fxr_test} PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL: ")
    endforeach()
endif()
