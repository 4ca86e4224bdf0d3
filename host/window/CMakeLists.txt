# fxr_window: an SDL2 window showing frames scaled up (fxr view, fxr-panel --show-glass). Only
# when SDL2 (Debian's libsdl2-dev) was found; the top-level CMakeLists says so when it was not.
add_library(fxr_window STATIC frame_window.cpp)
target_include_directories(fxr_window PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fxr_window PUBLIC fxr::core fxr_platform PRIVATE SDL2::SDL2 fxr_warnings)
# Xlib (libx11-dev, SDL2's own dependency): a window another client destroys is a closed one.
# libX11 alone (not find_package(X11), which looks for, and caches, every X library there is).
find_path(FXR_XLIB_INCLUDE_DIR X11/Xlib.h)
find_library(FXR_XLIB_LIBRARY X11)
if(FXR_XLIB_INCLUDE_DIR AND FXR_XLIB_LIBRARY)
    target_sources(fxr_window PRIVATE x11_errors.cpp)
    target_include_directories(fxr_window PRIVATE ${FXR_XLIB_INCLUDE_DIR})
    target_link_libraries(fxr_window PRIVATE ${FXR_XLIB_LIBRARY})
    target_compile_definitions(fxr_window PRIVATE FXR_HAVE_X11=1)
endif()
