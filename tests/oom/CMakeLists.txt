# The host's model loader (host/platform: file_io, loaded_body, its messages and texture reader)
# and the core, built without the
# sanitizers (ASan's allocator aborts where the program's allocator throws std::bad_alloc), and a
# probe that loads a model under an address-space limit: oom_test.sh checks what it says.
cmake_minimum_required(VERSION 3.21)
project(fxr_oom LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# What the loader uses is in every configuration: the smallest core builds quickest.
set(FXR_WITH_WIRE OFF)
set(FXR_WITH_FLAT OFF)
set(FXR_WITH_PHONG OFF)
set(FXR_WITH_PERSPECTIVE OFF)
set(FXR_WITH_RGB OFF)
set(FXR_WITH_SPECULAR OFF)
set(FXR_WITH_DISTANCE OFF)
set(FXR_TARGET_GRAY8 OFF)
set(FXR_TARGET_GRAY4 OFF)
set(FXR_FORCED_INLINE OFF)  # the loader is what runs here, not the rasteriser
add_subdirectory(${FXR_SOURCE} fxr)
set(_fxr_platform ${FXR_SOURCE}/host/platform)
add_executable(oom_probe probe.cpp ${_fxr_platform}/file_io.cpp ${_fxr_platform}/loaded_body.cpp ${_fxr_platform}/load_messages.cpp
                         ${_fxr_platform}/texture_image.cpp ${_fxr_platform}/ppm.cpp)
target_include_directories(oom_probe PRIVATE ${_fxr_platform} ${FXR_SOURCE}/src)  # load_messages reads the core's text_lines.hpp
find_package(PNG REQUIRED)
target_link_libraries(oom_probe PRIVATE fxr::core PNG::PNG)
