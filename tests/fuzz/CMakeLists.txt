# libFuzzer targets, built by clang only (the fuzz preset): the OBJ reader, and the whole pipeline.
# tests/fuzz/run.sh builds them and runs each for a bounded time on its seed corpus.
add_executable(fuzz_obj_parse fuzz_obj_parse.cpp)
add_executable(fuzz_pipeline fuzz_pipeline.cpp)
foreach(target fuzz_obj_parse fuzz_pipeline)
    target_link_libraries(${target} PRIVATE fxr::internals fxr_warnings)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
