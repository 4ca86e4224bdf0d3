find_package(PNG REQUIRED)
find_package(glm REQUIRED)  # the float reference only; never linked into the core

set(default_body ${PROJECT_SOURCE_DIR}/tests/data/models/real/cow.obj)
add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/default_body.cpp
    COMMAND ${CMAKE_COMMAND} -DINPUT=${default_body} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/default_body.cpp
            -DFUNCTION=default_body_text -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
    DEPENDS ${default_body} ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
    COMMENT "Embedding the default body")

# Everything of the CLI but main(), so that tests can drive the commands in-process.
add_library(fxr_host STATIC
    file_io.cpp
    image_io.cpp
    loaded_body.cpp
    options.cpp
    reference.cpp
    render_command.cpp
    compare_command.cpp
    info_command.cpp
    bake_command.cpp
    scene_file.cpp
    reference_scene.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/default_body.cpp
)
target_include_directories(fxr_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fxr_host PUBLIC fxr::core glm::glm PRIVATE fxr_warnings PNG::PNG)

add_executable(fxr main.cpp)
target_link_libraries(fxr PRIVATE fxr_host fxr_warnings)
target_compile_definitions(fxr PRIVATE FXR_VERSION="${PROJECT_VERSION}")
set_target_properties(fxr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
