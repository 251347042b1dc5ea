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

option(TUFT_INSTALL "Generate the install rules, the exported CMake package and the package" ON)

include(GNUInstallDirs)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Warnings for our own targets only (VTK's headers are system headers). Libraries link it as
# $<BUILD_INTERFACE:tuft_warnings>, so that it stays out of the installed package's interface.
add_library(tuft_warnings INTERFACE)
target_compile_options(tuft_warnings INTERFACE -Wall -Wextra -Wshadow -Wpedantic)

if(TUFT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the bundled heads and samples live in the source tree. The programs find them from
# where they are (tuft::vtk::dataDirectory, docs/install.md): <prefix>/share/tuft when
# installed, the build tree's share/tuft (a link to this folder, laid out like the prefix) when
# built; $TUFT_DATA_DIR overrides both.
set(TUFT_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(TUFT_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/tuft")
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/share")
if(NOT EXISTS "${CMAKE_BINARY_DIR}/share/tuft")
  file(CREATE_LINK "${TUFT_DATA_DIR}" "${CMAKE_BINARY_DIR}/share/tuft" SYMBOLIC COPY_ON_ERROR)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
# OpenMesh is the tests' independent reference for mesh topology; the libraries do not use it.
if(TUFT_BUILD_TESTS)
  find_package(OpenMesh REQUIRED)
endif()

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
  # The modules each target links (the list above is their union, which the tests use freely).
  # The bridge's public headers use the first three; what a target adds is its own.
  set(TUFT_VTK_BRIDGE_PUBLIC_MODULES VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore)
  set(TUFT_VTK_BRIDGE_PRIVATE_MODULES
    VTK::CommonExecutionModel VTK::CommonMisc VTK::FiltersCore VTK::ImagingCore
    VTK::IOGeometry VTK::IOImage VTK::IOPLY VTK::IOXML VTK::IOXMLParser VTK::RenderingOpenGL2)
  set(TUFT_VTK_MODELER_MODULES
    VTK::CommonExecutionModel VTK::FiltersSources VTK::InteractionStyle VTK::InteractionWidgets
    VTK::RenderingLOD VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::GUISupportQt)
  set(TUFT_VTK_TOOLS_MODULES VTK::FiltersCore VTK::IOPLY)
  find_package(CLI11 REQUIRED)
  add_subdirectory(libtuft/vtk)
  add_subdirectory(app)
endif()

if(TUFT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(TUFT_INSTALL)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/TuftInstall.cmake)
endif()
