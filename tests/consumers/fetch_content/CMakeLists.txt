# A program that fetches fxr with FetchContent (here from a local path: FXR_SOURCE) and links it.
cmake_minimum_required(VERSION 3.21)
project(fxr_consumer_fetch_content LANGUAGES CXX)
include(FetchContent)
set(FXR_TARGET_GRAY8 OFF)  # the program renders RGB565 only
set(FXR_TARGET_GRAY4 OFF)
FetchContent_Declare(fxr SOURCE_DIR ${FXR_SOURCE})
FetchContent_MakeAvailable(fxr)
add_executable(smallest ${FXR_EXAMPLES}/smallest/main.cpp)
target_include_directories(smallest PRIVATE ${FXR_EXAMPLES}/smallest)
target_link_libraries(smallest PRIVATE fxr::core)
