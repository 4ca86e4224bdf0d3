# fxr-m3.elf, the core's program on the mps2-an385 board (fxr::mps2_an385) with the bodies
# FXR_BODY_HEADERS names: added by this folder's project (CMakeLists.txt) and by the top level's
# bare-metal build when it is given bodies and the boards (the suite's Cortex-M0+ build,
# tests/cross/cross_build.sh: one build for the integer rule, the bare-metal examples and these frames).
fxr_add_firmware(fxr-m3 SOURCES ${CMAKE_CURRENT_LIST_DIR}/frame_report.cpp ${CMAKE_CURRENT_LIST_DIR}/main.cpp
                 LIBRARIES fxr::mps2_an385 fxr::core BODIES ${FXR_BODY_HEADERS})
