# fxr view: the live window (host/window) on the render command's frames. Only with SDL2.
add_library(fxr_view STATIC view_state.cpp sdl_events.cpp view_command.cpp)
target_include_directories(fxr_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fxr_view PUBLIC fxr_host fxr_window SDL2::SDL2 PRIVATE fxr_warnings)
target_compile_definitions(fxr_view PUBLIC FXR_HAVE_VIEW=1)
