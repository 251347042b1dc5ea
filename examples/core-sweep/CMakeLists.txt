# A program of another project using only the geometry core: find_package(tuft) asks for the
# core component alone, so VTK need not be installed.
cmake_minimum_required(VERSION 3.21)
project(tuft_core_sweep LANGUAGES CXX)
find_package(tuft 0.1 CONFIG REQUIRED COMPONENTS core)
add_executable(core-sweep main.cpp)
target_link_libraries(core-sweep PRIVATE tuft::core)
