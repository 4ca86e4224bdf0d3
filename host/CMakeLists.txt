find_package(PNG REQUIRED)
find_package(glm REQUIRED)  # the float reference only; never linked into the core or the firmware
find_package(nlohmann_json 3 REQUIRED)  # header-only: the JSON of fxr compare and fxr info --json
# giflib: fxr render --turntable's animated GIF. Optional, as SDL2 is: a build without it (a board's
# cross build where libgif-dev:ARCH is not installed) leaves --turntable out and says so.
find_package(GIF 5)
if(NOT GIF_FOUND)
    message(STATUS "giflib not found: fxr render --turntable is left out (Debian's libgif-dev; "
                   "scripts/install-deps.sh installs it)")
endif()
# OSMesa (Mesa's off-screen OpenGL, no display) and GLU: fxr compare --reference opengl, the scene
# drawn by a real OpenGL. Optional, as giflib is: a build without them says so to --reference opengl.
# Neither is linked: reference/opengl_library.cpp loads both (dlopen) the first time the reference
# draws, so that every other command starts without them and the 17 libraries they bring (LLVM,
# ICU, libxml2, z3 among them), and a machine without them gets one line naming the package (the Debian package
# recommends them: the top-level CMakeLists). The headers give the types; the libraries are looked
# for only so that a build has the reference where the target's packages are (a cross build would
# find the host's headers, /usr/include/GL being shared).
# FXR_OPENGL_REFERENCE=OFF leaves it out even where they are installed (a build as a machine
# without them has it).
option(FXR_OPENGL_REFERENCE "fxr compare --reference opengl, where OSMesa and GLU are found" ON)
set(FXR_OSMESA_FOUND FALSE)
if(FXR_OPENGL_REFERENCE)
    find_path(FXR_OSMESA_INCLUDE_DIR GL/osmesa.h)
    find_library(FXR_OSMESA_LIBRARY OSMesa)
    find_path(FXR_GLU_INCLUDE_DIR GL/glu.h)
    find_library(FXR_GLU_LIBRARY GLU)
    if(FXR_OSMESA_INCLUDE_DIR AND FXR_OSMESA_LIBRARY AND FXR_GLU_INCLUDE_DIR AND FXR_GLU_LIBRARY)
        set(FXR_OSMESA_FOUND TRUE)
        set_property(GLOBAL APPEND PROPERTY FXR_DEBIAN_RECOMMENDS "libosmesa6 (>= 10.2~)" "libglu1-mesa | libglu1")
    else()
        message(STATUS "OSMesa or GLU not found: fxr compare --reference opengl is left out (Debian's "
                       "libosmesa6-dev and libglu1-mesa-dev; scripts/install-deps.sh installs them)")
    endif()
else()
    message(STATUS "FXR_OPENGL_REFERENCE off: fxr compare --reference opengl is left out")
endif()

# Everything of the CLI but main(), so that tests can drive the commands in-process.
add_library(fxr_host STATIC
    png.cpp
    bitmap_font.cpp
    render_command.cpp
    render_target.cpp
    compare_command.cpp
    compare_json.cpp
    compare_metrics.cpp
    info_command.cpp
    bake_command.cpp
    scene_file.cpp
    reference/mesh.cpp
    reference/camera.cpp
    reference/clip.cpp
    reference/light.cpp
    reference/raster.cpp
    reference/surface.cpp
    reference/texture.cpp
    reference/frame.cpp
    reference/scenes.cpp
    reference/opengl_scene.cpp
)
target_include_directories(fxr_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fxr_host PUBLIC fxr_platform fxr::measure glm::glm PNG::PNG
                               PRIVATE nlohmann_json::nlohmann_json fxr_warnings fxr::internals)
if(GIF_FOUND)
    target_sources(fxr_host PRIVATE gif.cpp)
    target_link_libraries(fxr_host PUBLIC GIF::GIF)
    target_compile_definitions(fxr_host PUBLIC FXR_HAVE_GIF=1)
endif()
if(FXR_OSMESA_FOUND)
    target_sources(fxr_host PRIVATE reference/opengl.cpp reference/opengl_library.cpp)
    # Those two files' alone.
    target_include_directories(fxr_host PRIVATE ${FXR_OSMESA_INCLUDE_DIR} ${FXR_GLU_INCLUDE_DIR})
    target_compile_definitions(fxr_host PUBLIC FXR_HAVE_OSMESA=1)
else()
    target_sources(fxr_host PRIVATE reference/opengl_unavailable.cpp)
endif()

add_executable(fxr main.cpp)
target_link_libraries(fxr PRIVATE fxr_host fxr_warnings)
target_compile_definitions(fxr PRIVATE FXR_VERSION="${PROJECT_VERSION}")
set_target_properties(fxr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

if(TARGET fxr_window)  # SDL2 found (the top-level CMakeLists)
    add_subdirectory(view)
    target_link_libraries(fxr PRIVATE fxr_view)
endif()

if(FXR_INSTALL)  # with the core (src/CMakeLists.txt): a firmware project gets fxr bake
    install(TARGETS fxr RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
