# The examples, each a program a user would copy (its README says how it is built on its own), built
# against fxr::core and run by CTest (tests/examples/): the smallest program, OBJ text in the
# program's storage, strip rendering to a sink, and a target of your own.
foreach(_fxr_example smallest obj_text bands custom_target)
    add_executable(example_${_fxr_example} ${_fxr_example}/main.cpp)
    target_link_libraries(example_${_fxr_example} PRIVATE fxr::core fxr_warnings)
    target_include_directories(example_${_fxr_example} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/smallest)
endforeach()
# The custom target's pipeline (mono_pages_target.cpp), compiled once for the example and its test
# (tests/examples/): at -O0 in a sanitizer build (GCC 12 with ASan + UBSan: 13 s of CPU against
# 24 s at -Og, 38 s at -O1); it draws a few 128x64 frames.
add_library(example_mono_pages_target OBJECT custom_target/mono_pages_target.cpp)
target_link_libraries(example_mono_pages_target PUBLIC fxr::core PRIVATE fxr_warnings)
target_include_directories(example_mono_pages_target PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/custom_target)
if(FXR_SANITIZE)
    target_compile_options(example_mono_pages_target PRIVATE -O0)
endif()
target_link_libraries(example_custom_target PRIVATE example_mono_pages_target)
