# Builds the example plugin against an installed forcedist.
cmake_minimum_required(VERSION 3.16)
project(forcedist_shear_penalty LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(forcedist 0.1 REQUIRED)
add_library(forcedist_shear_penalty MODULE shear_penalty.cpp)
target_link_libraries(forcedist_shear_penalty PRIVATE forcedist::framework)
