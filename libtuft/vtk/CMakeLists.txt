# tuft_vtk: the thin bridge from libtuft's plain arrays to VTK (vtkPolyData, readers,
# writers, offscreen rendering, image comparison). VTK is linked here and nowhere in the core.
file(GLOB TUFT_VTK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB TUFT_VTK_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/tuft/vtk/*.h)

add_library(tuft_vtk ${TUFT_VTK_SOURCES} ${TUFT_VTK_HEADERS})
target_include_directories(tuft_vtk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tuft_vtk
  PUBLIC tuft_core ${TUFT_VTK_BRIDGE_PUBLIC_MODULES}
  PRIVATE ${TUFT_VTK_BRIDGE_PRIVATE_MODULES} $<BUILD_INTERFACE:tuft_warnings>)
vtk_module_autoinit(TARGETS tuft_vtk
  MODULES ${TUFT_VTK_BRIDGE_PUBLIC_MODULES} ${TUFT_VTK_BRIDGE_PRIVATE_MODULES})
# Installed as tuft::vtk (cmake/TuftInstall.cmake): libtuft_vtk.a.
set_target_properties(tuft_vtk PROPERTIES EXPORT_NAME vtk)
# The data folder is looked for from the running program (dataDirectory in head_io.cpp): the
# path from the installed bindir to <datadir>/tuft, and the configured install folder as the
# last resort. Neither names the source or the build tree.
file(RELATIVE_PATH TUFT_DATA_DIR_FROM_BINDIR "${CMAKE_INSTALL_FULL_BINDIR}"
  "${CMAKE_INSTALL_FULL_DATADIR}/tuft")
target_compile_definitions(tuft_vtk PRIVATE
  TUFT_DATA_DIR_FROM_BINDIR="${TUFT_DATA_DIR_FROM_BINDIR}"
  TUFT_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/tuft")
# In the build tree tuft::vtk also brings every module the project finds, for the tests and
# benchmarks, which use VTK freely; the programs link tuft_vtk and their own modules, and the
# installed tuft::vtk is tuft_vtk alone.
add_library(tuft_vtk_with_all_modules INTERFACE)
target_link_libraries(tuft_vtk_with_all_modules INTERFACE tuft_vtk ${VTK_LIBRARIES})
add_library(tuft::vtk ALIAS tuft_vtk_with_all_modules)
# The library is static, so its users link its private dependencies too: each package found
# below has its find_dependency in cmake/tuftConfig.cmake.in (install.example.vtk-export fails
# without it).
# The bundled heads' metadata (data/heads/<name>.json) is read in head_io.cpp.
target_link_libraries(tuft_vtk PRIVATE nlohmann_json::nlohmann_json)
# render.cpp opens the X display itself before VTK would abort without one.
find_package(X11 REQUIRED)
target_link_libraries(tuft_vtk PRIVATE X11::X11)
# glTF 2.0 and FBX export (scene_export.cpp) go through Assimp; its headers stay private.
find_package(assimp 5.2 REQUIRED)
target_link_libraries(tuft_vtk PRIVATE assimp::assimp)
# The .vtp heads' XML is checked with expat (head_check_vtp_xml.cpp), the parser VTK's own
# XML reader uses, before VTK parses it.
find_package(EXPAT REQUIRED)
target_link_libraries(tuft_vtk PRIVATE EXPAT::EXPAT)
# Baseline pictures are read with libpng directly (png_read.cpp), under its error handling.
find_package(PNG REQUIRED)
target_link_libraries(tuft_vtk PRIVATE PNG::PNG)
