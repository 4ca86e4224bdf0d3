# fxr-panel: the board program (spidev + libgpiod) on the portable drivers (firmware/drivers/panel: fxr::panel),
# the panel emulator.
include(gpiod.cmake)

# Everything but main(), so that the tests drive the program and its parts in-process.
add_library(fxr_panel_lib STATIC
    panel_emulator.cpp
    panel_messages.cpp
    panel_options.cpp
    panel_program.cpp
    spidev_transport.cpp
    turning_body.cpp
)
target_include_directories(fxr_panel_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fxr_panel_lib PUBLIC fxr::panel fxr_platform fxr_gpio_lines PRIVATE fxr_warnings)
if(TARGET fxr_window)  # SDL2 found: --show-glass
    target_sources(fxr_panel_lib PRIVATE glass_window.cpp)
    target_link_libraries(fxr_panel_lib PUBLIC fxr_window)
    target_compile_definitions(fxr_panel_lib PRIVATE FXR_HAVE_WINDOW=1)
endif()

add_executable(fxr-panel main.cpp)
target_link_libraries(fxr-panel PRIVATE fxr_panel_lib fxr_warnings)
target_compile_definitions(fxr-panel PRIVATE FXR_VERSION="${PROJECT_VERSION}")
set_target_properties(fxr-panel PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
if(FXR_INSTALL)
    install(TARGETS fxr-panel RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
