# fxr_float_twin (fxr::float_twin): the bench's float twin (float_renderer.hpp: the core's pipeline
# in float, for the comparisons of the bench) as a library that needs the core alone, so a bare-metal
# program links it too. Included by bench/CMakeLists.txt, and by the top-level CMakeLists.txt when
# FXR_FLOAT_TWIN is on (firmware/fxr-m3's fxr-twin.elf).
include_guard(GLOBAL)
add_library(fxr_float_twin STATIC ${CMAKE_CURRENT_LIST_DIR}/float_view.cpp ${CMAKE_CURRENT_LIST_DIR}/float_renderer.cpp)
add_library(fxr::float_twin ALIAS fxr_float_twin)
target_include_directories(fxr_float_twin PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(fxr_float_twin PUBLIC fxr::core PRIVATE fxr_warnings)
# -fno-math-errno: as a float build for an MCU is compiled (sqrtf one instruction with an FPU).
target_compile_options(fxr_float_twin PRIVATE -fno-math-errno)
