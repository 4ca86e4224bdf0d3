# A program that finds an installed fxr: find_package(fxr) and the imported targets fxr::core and
# fxr::panel (the panel drivers, installed with it: their headers' folder must be there).
cmake_minimum_required(VERSION 3.21)
project(fxr_consumer_find_package LANGUAGES CXX)
find_package(fxr 0.2 REQUIRED)
add_executable(smallest ${FXR_EXAMPLES}/smallest/main.cpp)
target_include_directories(smallest PRIVATE ${FXR_EXAMPLES}/smallest)
target_link_libraries(smallest PRIVATE fxr::core fxr::panel)
