# fxr_window: an SDL2 window showing frames scaled up (fxr view, fxr-panel --show-glass). Only
# when SDL2 (Debian's libsdl2-dev) was found; the top-level CMakeLists says so when it was not.
add_library(fxr_window STATIC frame_window.cpp)
target_include_directories(fxr_window PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fxr_window PUBLIC fxr::core PRIVATE SDL2::SDL2 fxr_warnings)
