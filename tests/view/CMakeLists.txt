# The live windows (fxr view, fxr-panel --show-glass) under a virtual X server of their own, and
# the animated output (fxr render --turntable), checked with decoders the project did not write
# (Pillow; X's xwd dumps). The window tests skip only when SDL2 was not found at configure time;
# with it, a missing Xvfb, xdotool, xwd or Pillow fails them.
find_program(FXR_XVFB Xvfb)           # xvfb
find_program(FXR_XDOTOOL xdotool)     # xdotool: the mouse and the keys
find_program(FXR_XWD xwd)             # x11-apps: the window's pixels
# Debian's own python3, which python3-pil (Pillow) is for, whatever else is on PATH.
find_program(FXR_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(TARGET fxr_window)
    set(_fxr_have_window 1)
else()
    set(_fxr_have_window 0)
endif()

add_test(NAME view_window COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view_window_test.sh $<TARGET_FILE:fxr> ${_fxr_have_window}
                                  ${FXR_XVFB} ${FXR_XDOTOOL} ${FXR_XWD} ${FXR_DEBIAN_PYTHON3})
add_test(NAME panel_window COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/panel_window_test.sh $<TARGET_FILE:fxr-panel> ${_fxr_have_window}
                                   ${FXR_XVFB} ${FXR_XDOTOOL} ${FXR_XWD} ${FXR_DEBIAN_PYTHON3})
# One at a time: two Xvfb started together with -displayfd can pick the same display, and then a
# test's window may open on the other's server (1 run in 10 waited out its 30 s for the window).
set_tests_properties(view_window panel_window PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 RESOURCE_LOCK xvfb)  # 5-8 s at a load of 20 (release)
# SDL's X11 driver named: left to choose, SDL 2.26 fell back to its invisible "offscreen" driver in
# 2 of 30 starts on Xvfb (fxr view then refuses to run: no display), never with x11 asked for.
set_property(TEST view_window panel_window APPEND PROPERTY ENVIRONMENT "SDL_VIDEODRIVER=x11")
if(FXR_SANITIZE)
    # SDL leaves allocations of D-Bus and of the X11 libraries it dlopens (and unloads, so that
    # LeakSanitizer cannot name them or be told to pass them over) at exit: no leak checks of the
    # window programs here. Their code but the window is leak-checked by the other tests
    # (view_state_test, the CLI and panel tests); ASan and UBSan still check everything.
    set_property(TEST view_window panel_window APPEND PROPERTY ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
add_test(NAME turntable COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/turntable_test.sh $<TARGET_FILE:fxr> ${FXR_DEBIAN_PYTHON3}
                                ${PROJECT_SOURCE_DIR}/tests/data)
