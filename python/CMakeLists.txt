# The Python module `tuft._tuft`: the VTK-free core (tuft::core) compiled from this repository's
# sources, bound with nanobind. Built by scikit-build-core (`pip install ./python`, see
# docs/python.md); everything the package holds is installed in the component "python".
cmake_minimum_required(VERSION 3.21)
project(tuft_python LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# The core alone: no VTK, no applications, no tests.
set(TUFT_BUILD_VTK OFF CACHE BOOL "" FORCE)
set(TUFT_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(TUFT_SANITIZE OFF CACHE BOOL "" FORCE)
set(TUFT_INSTALL OFF CACHE BOOL "" FORCE) # the C++ install rules: not for the Python package
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. tuft EXCLUDE_FROM_ALL)

find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(nanobind CONFIG REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

nanobind_add_module(_tuft NB_STATIC
  src/module.cpp src/values.cpp src/attributes.cpp src/project.cpp src/mesh.cpp src/head.cpp)
target_link_libraries(_tuft PRIVATE tuft::core nlohmann_json::nlohmann_json)

install(TARGETS _tuft LIBRARY DESTINATION tuft COMPONENT python)

# The type stub, made from the built module's signatures and docstrings.
nanobind_add_stub(_tuft_stub MODULE _tuft OUTPUT _tuft.pyi PYTHON_PATH $<TARGET_FILE_DIR:_tuft>
  DEPENDS _tuft MARKER_FILE py.typed)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/_tuft.pyi ${CMAKE_CURRENT_BINARY_DIR}/py.typed
  DESTINATION tuft COMPONENT python)

# The bundled heads, so that the builtin head of a project is found in an installed package.
file(GLOB heads ${CMAKE_CURRENT_SOURCE_DIR}/../data/heads/*.ply
  ${CMAKE_CURRENT_SOURCE_DIR}/../data/heads/*.json)
install(FILES ${heads} DESTINATION tuft/data/heads COMPONENT python)
