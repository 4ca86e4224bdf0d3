# The integer rule on the real target: fxr_core and the panel drivers as the suite's Cortex-M0+ build
# compiled them (an FPU-less CPU; the fixture cross_m0plus, tests/cross/cross_build.sh) must not need
# soft-float helpers, the heap or the exception/RTTI runtime (see check_core_symbols.sh), and the
# checker itself must catch such symbols (check_core_symbols_selftest.sh).
# Included from tests/CMakeLists.txt. A missing cross toolchain makes both tests FAIL, not pass.

set(_fxr_m0_dir ${CMAKE_BINARY_DIR}/cross/m0plus)
find_program(FXR_ARM_NONE_EABI_GXX arm-none-eabi-g++)

if(FXR_ARM_NONE_EABI_GXX)
    add_test(NAME core_integer_rule_cortex_m0plus
             COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_core_symbols.sh ${_fxr_m0_dir}/build)
    set_tests_properties(core_integer_rule_cortex_m0plus PROPERTIES FIXTURES_REQUIRED cross_m0plus TIMEOUT 60)
    add_test(NAME core_integer_rule_selftest
             COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_core_symbols_selftest.sh ${_fxr_m0_dir}/selftest)
else()
    set(_fxr_m0_missing "arm-none-eabi-g++ not found: install gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-dev, then re-run cmake")
    message(WARNING "${_fxr_m0_missing} (the integer-rule tests will fail until then)")
    foreach(_fxr_test core_integer_rule_cortex_m0plus core_integer_rule_selftest)
        add_test(NAME ${_fxr_test} COMMAND ${CMAKE_COMMAND} -E echo "FAIL: ${_fxr_m0_missing}")
        set_tests_properties(${_fxr_test} PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL: ")
    endforeach()
endif()
