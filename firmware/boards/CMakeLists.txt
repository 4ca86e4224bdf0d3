# The boards: what a bare-metal program needs of the chip and board it runs on, as targets a program
# links (fxr_add_firmware's LIBRARIES). Added by the top-level CMakeLists.txt when FXR_BOARDS is on
# (firmware/fxr-m3 and firmware/fxr-oled set it). The sources are the program's own (INTERFACE), so
# each is compiled with its program's CPU and flags (the M4F's reset handler enables the FPU).
#   fxr::cortex_m     every Cortex-M program: the vector table and reset handler (startup.cpp),
#                     semihosting (semihosting.hpp: print, the command line, exit)
#   fxr::mps2_an385   Arm's MPS2 board with the AN385 image (qemu mps2-an385, and mps2-an386 for the
#                     M4: the same map): the Cortex-M parts and the board's linker script
#   fxr::lm3s6965     the Stellaris LM3S6965 (qemu lm3s6965evb): the Cortex-M parts, its linker
#                     script and the SSI0 transport for its SSD0323 OLED (ssi0_transport.hpp)
add_library(fxr_cortex_m INTERFACE)
add_library(fxr::cortex_m ALIAS fxr_cortex_m)
target_sources(fxr_cortex_m INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/cortex-m/startup.cpp
                                      ${CMAKE_CURRENT_SOURCE_DIR}/cortex-m/semihosting.cpp)
target_include_directories(fxr_cortex_m INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/cortex-m)

# fxr_board(NAME LINKER_SCRIPT SOURCES...): the board NAME (fxr::NAME) on the Cortex-M parts.
function(fxr_board name linker_script)
    add_library(fxr_${name} INTERFACE)
    add_library(fxr::${name} ALIAS fxr_${name})
    target_sources(fxr_${name} INTERFACE ${ARGN})
    target_link_libraries(fxr_${name} INTERFACE fxr_cortex_m)
    target_link_options(fxr_${name} INTERFACE -T ${linker_script})
    set_target_properties(fxr_${name} PROPERTIES INTERFACE_LINK_DEPENDS ${linker_script})
endfunction()

fxr_board(mps2_an385 ${CMAKE_CURRENT_SOURCE_DIR}/mps2-an385/mps2_an385.ld)
fxr_board(lm3s6965 ${CMAKE_CURRENT_SOURCE_DIR}/lm3s6965/lm3s6965.ld ${CMAKE_CURRENT_SOURCE_DIR}/lm3s6965/ssi0_transport.cpp)
target_include_directories(fxr_lm3s6965 INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/lm3s6965)
