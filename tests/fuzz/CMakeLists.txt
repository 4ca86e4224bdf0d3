# libFuzzer targets, built by clang only (the fuzz preset): the OBJ reader, the MTL reader, the whole
# pipeline, the scene-file parser, the panel's config file, the decimal readers and printers, the
# panel's changed-window planner and the panel emulator. tests/fuzz/run.sh builds them and runs each
# for a bounded time on its seed corpus (README.md here), naming the same targets.
set(targets fuzz_obj_parse fuzz_mtl_parse fuzz_pipeline fuzz_scene_file fuzz_panel_config fuzz_decimal fuzz_changed_spans
            fuzz_panel_emulator)

# The panel program's parts that need neither spidev nor libgpiod (on the drivers, fxr::panel), and the scene-file parser
# with the render target it draws into (host/render_target.cpp); each
# library one translation unit (a unity build), which halves the time they add to fuzz_build.
set(firmware ${PROJECT_SOURCE_DIR}/firmware/fxr-panel)
add_library(fuzz_parts STATIC ${firmware}/gpio_chip.cpp ${firmware}/panel_emulator.cpp ${firmware}/panel_options.cpp
                              ${PROJECT_SOURCE_DIR}/host/scene_file.cpp ${PROJECT_SOURCE_DIR}/host/render_target.cpp)
target_include_directories(fuzz_parts PUBLIC ${firmware} ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(fuzz_parts PUBLIC fxr::panel fxr_platform PRIVATE fxr::internals fxr_warnings)
set_target_properties(fuzz_parts fxr_platform fxr_panel PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
# Bounds-checked standard containers in the panel's parts (the emulator's GRAM is a vector).
target_compile_definitions(fuzz_parts PRIVATE _GLIBCXX_ASSERTIONS)

add_executable(fuzz_obj_parse fuzz_obj_parse.cpp)
add_executable(fuzz_mtl_parse fuzz_mtl_parse.cpp)
# The loader's words for the readers' errors (host/platform/load_messages.hpp) on the same texts.
target_link_libraries(fuzz_obj_parse PRIVATE fxr_platform)
target_link_libraries(fuzz_mtl_parse PRIVATE fxr_platform)
add_executable(fuzz_pipeline fuzz_pipeline.cpp)
add_executable(fuzz_decimal fuzz_decimal.cpp)
target_link_libraries(fuzz_decimal PRIVATE fxr_platform)
foreach(target fuzz_scene_file fuzz_panel_config fuzz_changed_spans fuzz_panel_emulator)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE fuzz_parts)
endforeach()
# fxr render's command line (parse_render_options) for fuzz_panel_config: the command and its PNG
# writer, which it links.
find_package(PNG REQUIRED)
find_package(GIF 5 REQUIRED)
add_library(fuzz_render_parts STATIC ${PROJECT_SOURCE_DIR}/host/render_command.cpp ${PROJECT_SOURCE_DIR}/host/png.cpp
                                     ${PROJECT_SOURCE_DIR}/host/gif.cpp)
target_include_directories(fuzz_render_parts PUBLIC ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(fuzz_render_parts PUBLIC fuzz_parts PNG::PNG GIF::GIF PRIVATE fxr::internals fxr_warnings)
set_target_properties(fuzz_render_parts PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_link_libraries(fuzz_panel_config PRIVATE fuzz_render_parts)
foreach(target ${targets})
    target_link_libraries(${target} PRIVATE fxr::internals fxr_warnings)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
