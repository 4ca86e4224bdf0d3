# fxr_window: an SDL2 window showing frames scaled up (fxr view, fxr-panel --show-glass). Only
# when SDL2 (Debian's libsdl2-dev) was found; the top-level CMakeLists says so when it was not.
# SDL's headers alone: sdl_library.cpp loads libSDL2 (dlopen) when the first window opens, so that
# fxr's other commands and fxr-panel without --show-glass start without it and the libraries it
# brings (the Debian package recommends it: the top-level CMakeLists).
add_library(fxr_window STATIC frame_window.cpp sdl_library.cpp)
target_include_directories(fxr_window PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                      PRIVATE $<TARGET_PROPERTY:SDL2::SDL2,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(fxr_window PUBLIC fxr::core fxr_platform PRIVATE fxr_warnings)
set_property(GLOBAL APPEND PROPERTY FXR_DEBIAN_RECOMMENDS "libsdl2-2.0-0 (>= 2.0.12)")
# Xlib (libx11-dev, SDL2's own dependency): a window another client destroys is a closed one.
# Its header alone, libX11 loaded as SDL2 is; the library looked for (libX11 alone: not
# find_package(X11), which looks for, and caches, every X library there is) so that the watch is
# built where the target has it.
find_path(FXR_XLIB_INCLUDE_DIR X11/Xlib.h)
find_library(FXR_XLIB_LIBRARY X11)
if(FXR_XLIB_INCLUDE_DIR AND FXR_XLIB_LIBRARY)
    target_sources(fxr_window PRIVATE x11_errors.cpp)
    target_include_directories(fxr_window PRIVATE ${FXR_XLIB_INCLUDE_DIR})
    target_compile_definitions(fxr_window PRIVATE FXR_HAVE_X11=1)
    set_property(GLOBAL APPEND PROPERTY FXR_DEBIAN_RECOMMENDS "libx11-6")
endif()
