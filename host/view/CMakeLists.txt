# fxr view: the live window (host/window) on the render command's frames. Only with SDL2.
# fxr_view_state: the controls without SDL (view_state.hpp), which the unit tests drive.
add_library(fxr_view_state STATIC view_state.cpp)
target_include_directories(fxr_view_state PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fxr_view_state PUBLIC fxr_host PRIVATE fxr_warnings)

# SDL's headers alone (its events' types): the window loads the library (host/window).
add_library(fxr_view STATIC sdl_events.cpp view_command.cpp)
target_include_directories(fxr_view PRIVATE $<TARGET_PROPERTY:SDL2::SDL2,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(fxr_view PUBLIC fxr_view_state fxr_window PRIVATE fxr_warnings)
target_compile_definitions(fxr_view PUBLIC FXR_HAVE_VIEW=1)
