# tuft_vtk: the thin bridge from libtuft's plain arrays to VTK (vtkPolyData, readers,
# writers, offscreen rendering, image comparison). VTK is linked here and nowhere in the core.
file(GLOB TUFT_VTK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB TUFT_VTK_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/tuft/vtk/*.h)

add_library(tuft_vtk ${TUFT_VTK_SOURCES} ${TUFT_VTK_HEADERS})
add_library(tuft::vtk ALIAS tuft_vtk)
target_include_directories(tuft_vtk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tuft_vtk PUBLIC tuft::core ${VTK_LIBRARIES} PRIVATE tuft_warnings)
target_compile_definitions(tuft_vtk PRIVATE TUFT_DEFAULT_DATA_DIR="${TUFT_DATA_DIR}")
vtk_module_autoinit(TARGETS tuft_vtk MODULES ${VTK_LIBRARIES})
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
