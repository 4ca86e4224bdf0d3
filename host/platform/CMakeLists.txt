# fxr_platform: what the CLI (host/) and the panel program (firmware/fxr-panel/) share: whole-file reading and
# all-or-nothing writing, the command line (option tables, help, suggestions), command-line numbers,
# the scene options, the body loaded from a file (or the built-in cow) with its materials and
# textures (libpng reads PNG textures) and PPM images; result.hpp, what their fallible functions
# return; the shared libraries some commands open when they need them (shared_library.hpp: dlopen,
# hence CMAKE_DL_LIBS). No GLM.
set(default_body ${PROJECT_SOURCE_DIR}/tests/data/models/real/cow.obj)
add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/default_body.cpp
    COMMAND ${CMAKE_COMMAND} -DINPUT=${default_body} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/default_body.cpp
            -DFUNCTION=default_body_text -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
    DEPENDS ${default_body} ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
    COMMENT "Embedding the default body")

# result.hpp alone (header-only): for what returns a host::Result without the rest of the platform
# (fxr-panel's GPIO lines, which the libgpiod 2.x build test builds on their own).
add_library(fxr_result INTERFACE)
target_include_directories(fxr_result INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

add_library(fxr_platform STATIC
    file_io.cpp
    command_line.cpp
    options.cpp
    scene_options.cpp
    loaded_body.cpp
    load_messages.cpp
    text_lines.cpp
    long_work.cpp
    texture_image.cpp
    ppm.cpp
    shared_library.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/default_body.cpp
)
target_include_directories(fxr_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(PNG REQUIRED)
target_link_libraries(fxr_platform PUBLIC fxr::core PRIVATE fxr::internals PNG::PNG ${CMAKE_DL_LIBS})
target_link_libraries(fxr_platform PRIVATE fxr_warnings)
