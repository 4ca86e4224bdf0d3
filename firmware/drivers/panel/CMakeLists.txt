# fxr::panel — the ST7789 / ILI9341 drivers as a library with the core's rules: no heap, no
# exceptions, no OS, caller storage, errors as values (status.hpp). A board gives it a Transport
# (transport.hpp); fxr-panel on Linux uses it through spidev + libgpiod (firmware/fxr-panel/), a bare-metal
# program through its SPI peripheral. Headers: <fxr_panel/...>. Built wherever the core is, bare
# metal included (tests/integer_rule.cmake checks its symbols on the Cortex-M0+ and M3).
add_library(fxr_panel STATIC
    src/band_sink.cpp
    src/changed_spans.cpp
    src/dcs.cpp
    src/driver.cpp
    src/frame_sender.cpp
    src/geometry.cpp
)
add_library(fxr::panel ALIAS fxr_panel)
target_include_directories(fxr_panel PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(fxr_panel PUBLIC fxr::core)  # band_sink.hpp: the core's BandSink and Rgb565Target
fxr_core_rules(fxr_panel)
