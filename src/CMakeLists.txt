# fxr::core — the integer-only renderer. No float, no heap, no exceptions, no OS (include/fxr/fixed.hpp).
# Its interface is include/fxr/; the stages below are grouped the way the pipeline reads:
#   mesh/    per body: OBJ text, winding, placement, normals, shared edges, and the one preparation path
#   view/    per frame: the camera and projection, near-plane clipping, the minimax checks
#   light/   the lighting model
#   frame/   the pipeline compiled for the built-in targets, bands, scenes of several bodies
# (the rasteriser and the frame's templates are include/fxr/detail/, for targets of your own)
#   measure/ fxr::measure: targets only comparison and the tests need, a library of their own

# The configuration (include/fxr/config.hpp) as options; exported with the target, so a program
# linking fxr::core compiles with the values its library was built with.
option(FXR_WITH_WIRE "Wireframe shading" ON)
option(FXR_WITH_FLAT "Flat (constant) shading" ON)
option(FXR_WITH_GOURAUD "Gouraud shading" ON)
option(FXR_WITH_PHONG "Phong shading" ON)
option(FXR_WITH_PERSPECTIVE "Perspective-correct interpolation" ON)
option(FXR_WITH_RGB "Three-channel (RGB) lighting" ON)
option(FXR_WITH_SPECULAR "The specular term (6.8, 6.9)" ON)
option(FXR_WITH_DISTANCE "The distance term (6.10)" ON)
option(FXR_WITH_TEXTURES "Textures, materials and vertex colours (surface.hpp)" ON)
set(FXR_MAX_LIGHTS 8 CACHE STRING "Lights a scene may hold, 1 to 8")
# The rasteriser's per-pixel paths forced inline (config.hpp's FXR_FORCE_INLINE), as the Arm counts
# are measured. OFF leaves the inlining to the compiler: the same frames (integers only), the
# pipeline's templates compiled in about a third of the time; the suite's sanitizer and
# cross-check builds use it (docs/suite-time.md).
option(FXR_FORCED_INLINE "Force the rasteriser's per-pixel paths inline (OFF: faster to compile, same frames)" ON)
option(FXR_TARGET_RGB565 "Compile render() for Rgb565Target" ON)
option(FXR_TARGET_GRAY8 "Compile render() for Gray8Target" ON)
option(FXR_TARGET_GRAY4 "Compile render() for Gray4Target" ON)
set(_fxr_config_definitions)
foreach(_fxr_switch WITH_WIRE WITH_FLAT WITH_GOURAUD WITH_PHONG WITH_PERSPECTIVE WITH_RGB WITH_SPECULAR WITH_DISTANCE
                    WITH_TEXTURES TARGET_RGB565 TARGET_GRAY8 TARGET_GRAY4)
    if(FXR_${_fxr_switch})
        list(APPEND _fxr_config_definitions FXR_${_fxr_switch}=1)
    else()
        list(APPEND _fxr_config_definitions FXR_${_fxr_switch}=0)
    endif()
endforeach()
list(APPEND _fxr_config_definitions FXR_MAX_LIGHTS=${FXR_MAX_LIGHTS})
if(NOT FXR_FORCED_INLINE)
    list(APPEND _fxr_config_definitions FXR_NO_FORCED_INLINE)
endif()
# config.hpp's FXR_CONFIG_ID of these switches: a program compiled with others stops there in words.
set(_fxr_config_id 0)
set(_fxr_weight 1)
foreach(_fxr_switch WITH_WIRE WITH_FLAT WITH_GOURAUD WITH_PHONG WITH_PERSPECTIVE WITH_RGB WITH_SPECULAR WITH_DISTANCE WITH_TEXTURES)
    if(FXR_${_fxr_switch})
        math(EXPR _fxr_config_id "${_fxr_config_id} + ${_fxr_weight}")
    endif()
    math(EXPR _fxr_weight "${_fxr_weight} * 2")
endforeach()
math(EXPR _fxr_config_id "${_fxr_config_id} + 512 * ${FXR_MAX_LIGHTS}")
list(APPEND _fxr_config_definitions FXR_LIBRARY_CONFIG=${_fxr_config_id})
set(FXR_CONFIG_DEFINITIONS ${_fxr_config_definitions} PARENT_SCOPE)

# The project's warnings, as flags (not a target: a project that adds this directory must not see one).
set(FXR_WARNING_FLAGS -Wall -Wextra -Wconversion -Wsign-conversion -Wshadow $<$<BOOL:${FXR_WERROR}>:-Werror>)
# GCC 12 at -O3 reports a false -Wrestrict inside std::string's operator+ (GCC bug 105651).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    list(APPEND FXR_WARNING_FLAGS -Wno-restrict)
endif()
set(FXR_WARNING_FLAGS ${FXR_WARNING_FLAGS} PARENT_SCOPE)

function(fxr_core_rules target)
    target_compile_features(${target} PUBLIC cxx_std_20)
    target_compile_options(${target} PRIVATE ${FXR_WARNING_FLAGS} -fno-exceptions -fno-rtti)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    # The integer rule, enforced by the compiler: on x86-64 any float or double in the core fails to
    # compile. (On ARM the toolchain file sets -mfloat-abi=soft and a test inspects the symbols.) GCC
    # only: clang 14 rejects the long double declarations of libstdc++'s headers under this flag, and
    # the clang build (fuzzing) is checked by the GCC one.
    if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        target_compile_options(${target} PRIVATE -mgeneral-regs-only)
    endif()
endfunction()

add_library(fxr_core STATIC
    mesh/decimal.cpp
    mesh/text_lines.cpp
    mesh/obj_parse.cpp
    mesh/mtl_parse.cpp
    mesh/corners.cpp
    mesh/winding.cpp
    mesh/holes.cpp
    mesh/polygon.cpp
    mesh/weld.cpp
    mesh/place.cpp
    mesh/normals.cpp
    mesh/edges.cpp
    mesh/prepare.cpp
    view/trig.cpp
    view/camera.cpp
    view/orbit.cpp
    view/clip.cpp
    view/minimax.cpp
    light/light.cpp
    frame/status.cpp
    frame/arrange.cpp
    frame/scenes.cpp
    frame/target_rgb565.cpp
    frame/target_gray8.cpp
    frame/target_gray4.cpp
)
add_library(fxr::core ALIAS fxr_core)
set_target_properties(fxr_core PROPERTIES EXPORT_NAME core OUTPUT_NAME fxr)
target_include_directories(fxr_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(fxr_core PUBLIC ${_fxr_config_definitions})
fxr_core_rules(fxr_core)

# Targets that only measurement needs (never installed, never linked into a board program), one
# file each so that they compile side by side; not built where the core is built alone.
if(NOT FXR_CORE_ONLY)
    add_library(fxr_measure STATIC measure/intensity8.cpp measure/levels888.cpp measure/face_id.cpp)
    add_library(fxr::measure ALIAS fxr_measure)
    target_link_libraries(fxr_measure PUBLIC fxr_core)
    target_include_directories(fxr_measure PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    fxr_core_rules(fxr_measure)
endif()

# The stages' own headers, for the unit tests, the bench and fxr info (not part of the interface).
add_library(fxr_internals INTERFACE)
add_library(fxr::internals ALIAS fxr_internals)
target_include_directories(fxr_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fxr_internals INTERFACE fxr_core)

# Installed: the core's library, include/fxr/, the CMake package (find_package(fxr): fxr::core) and
# fxr.pc for pkg-config, both carrying the configuration's definitions.
if(FXR_INSTALL)
    include(CMakePackageConfigHelpers)
    install(TARGETS fxr_core EXPORT fxrTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../include/fxr DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    install(EXPORT fxrTargets NAMESPACE fxr:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fxr)
    configure_package_config_file(fxrConfig.cmake.in ${PROJECT_BINARY_DIR}/fxrConfig.cmake
                                  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fxr)
    write_basic_package_version_file(${PROJECT_BINARY_DIR}/fxrConfigVersion.cmake COMPATIBILITY SameMinorVersion)
    install(FILES ${PROJECT_BINARY_DIR}/fxrConfig.cmake ${PROJECT_BINARY_DIR}/fxrConfigVersion.cmake
            DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fxr)
    list(TRANSFORM _fxr_config_definitions PREPEND -D OUTPUT_VARIABLE _fxr_pc_definitions)
    list(JOIN _fxr_pc_definitions " " FXR_PC_CFLAGS)
    file(RELATIVE_PATH FXR_PC_UP /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)  # ../.. from lib/pkgconfig
    configure_file(fxr.pc.in ${PROJECT_BINARY_DIR}/fxr.pc @ONLY)
    install(FILES ${PROJECT_BINARY_DIR}/fxr.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
