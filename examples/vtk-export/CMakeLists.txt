# A program of another project using the VTK bridge: tuft::vtk brings tuft::core and the VTK
# modules its headers use; the program reads the file back with VTK's XML reader, a module of
# its own choosing.
cmake_minimum_required(VERSION 3.21)
project(tuft_vtk_export LANGUAGES CXX)
find_package(tuft 0.1 CONFIG REQUIRED COMPONENTS core vtk)
find_package(VTK 9.1 REQUIRED COMPONENTS IOXML)
add_executable(vtk-export main.cpp)
target_link_libraries(vtk-export PRIVATE tuft::vtk VTK::IOXML)
