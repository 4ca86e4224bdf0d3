# fxr::core — the integer-only renderer. No float, no heap, no exceptions, no OS: see fixed.hpp.
# One file per stage, in pipeline order.
add_library(fxr_core STATIC
    status.cpp
    decimal.cpp
    obj_parse.cpp
    winding.cpp
    edges.cpp
    place.cpp
    normals.cpp
    body.cpp
    trig.cpp
    camera.cpp
    light.cpp
    clip.cpp
    render.cpp
    arrange.cpp
    minimax.cpp
    scene_render.cpp
)
add_library(fxr::core ALIAS fxr_core)
target_include_directories(fxr_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fxr_core PRIVATE fxr_warnings)
target_compile_options(fxr_core PRIVATE -fno-exceptions -fno-rtti)
# The integer rule, enforced by the compiler: on x86-64 any float or double in the core fails to
# compile. (On ARM the toolchain file sets -mfloat-abi=soft and a test inspects the symbols.) GCC
# only: clang 14 rejects the long double declarations of libstdc++'s headers under this flag, and
# the clang build (fuzzing) is checked by the GCC one.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(fxr_core PRIVATE -mgeneral-regs-only)
endif()
