# The display drivers, with the core's rules (no heap, no exceptions, no OS), so bare metal too.
# Added by the top-level CMakeLists.txt wherever the core is built.
#   fxr::panel   the ST7789 / ILI9341 drivers (panel/), when FXR_PANEL_DRIVERS is on
#   fxr::oled    the SSD0323 driver (oled/, header-only: ssd0323.hpp, ink_rows.hpp, band_sender.hpp) on
#                the one bus layer, whose headers are the panel drivers' (<fxr_panel/transport.hpp>,
#                <fxr_panel/status.hpp>: header-only too, so without FXR_PANEL_DRIVERS as well)
if(FXR_PANEL_DRIVERS)
    add_subdirectory(panel)
    # Installed and exported with the core (find_package(fxr): fxr::panel; <fxr_panel/...>).
    if(FXR_INSTALL)
        set_target_properties(fxr_panel PROPERTIES EXPORT_NAME panel)
        install(TARGETS fxr_panel EXPORT fxrTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
        install(DIRECTORY panel/include/fxr_panel DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    endif()
endif()

add_library(fxr_oled INTERFACE)
add_library(fxr::oled ALIAS fxr_oled)
target_include_directories(fxr_oled INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/oled ${CMAKE_CURRENT_SOURCE_DIR}/panel/include)
target_link_libraries(fxr_oled INTERFACE fxr::core)  # band_sender.hpp: the core's Gray4Target
