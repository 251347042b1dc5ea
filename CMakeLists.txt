cmake_minimum_required(VERSION 3.21)
project(tuft VERSION 0.1.0 LANGUAGES CXX C
  DESCRIPTION "A modeler for non-photorealistic 3D hair made of tufts")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TUFT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TUFT_BUILD_TESTS "Build the test suite" ON)
option(TUFT_BUILD_VTK "Build the VTK bridge and the applications" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Warnings for our own targets only (VTK's headers are system headers).
add_library(tuft_warnings INTERFACE)
target_compile_options(tuft_warnings INTERFACE -Wall -Wextra -Wshadow -Wpedantic)

if(TUFT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the bundled heads and samples live; the programs also honour $TUFT_DATA_DIR.
set(TUFT_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(libtuft)

if(TUFT_BUILD_VTK)
  # The one list of VTK modules the project uses.
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
    FiltersCore FiltersGeneral FiltersModeling FiltersSources FiltersHybrid
    ImagingCore ImagingHybrid
    IOCore IOGeometry IOImage IOLegacy IOPLY IOXML
    RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
    InteractionStyle InteractionWidgets TestingRendering
    GUISupportQt)
  find_package(CLI11 REQUIRED)
  add_subdirectory(libtuft/vtk)
  add_subdirectory(app)
endif()

if(TUFT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
