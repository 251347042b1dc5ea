# tuft-modeler: the Qt5 desktop modeler. Everything but main.cpp goes into a library that the
# QTest suite (tests/modeler) links, so that the tests drive the real main window.
find_package(Qt5 5.12 REQUIRED COMPONENTS Widgets)
set(CMAKE_AUTOMOC ON)

add_library(tuft_modeler STATIC
  commands.cpp commands.h
  document.cpp document.h
  fillpreview.cpp fillpreview.h
  hairview.cpp hairview.h hairview_input.cpp hairview_lod.cpp hairview_lod.h
  mainwindow.cpp mainwindow.h mainwindow_edits.cpp mainwindow_fill.cpp mainwindow_files.cpp
  mainwindow_menus.cpp mainwindow_presets.cpp
  outside_warning.cpp outside_warning.h
  panels.cpp panels.h
  progress.cpp progress.h
  recovery.cpp recovery.h
  references.cpp references.h
  swing.cpp swing.h swing_panel.cpp swing_panel.h mainwindow_swing.cpp
  mainwindow_symmetry.cpp mainwindow_groups.cpp
  transform_panel.cpp transform_panel.h
  tools.cpp tools.h
  tufttree.cpp tufttree.h)
target_include_directories(tuft_modeler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The bridge and the VTK modules the modeler itself uses (TUFT_VTK_MODELER_MODULES in the top
# CMakeLists.txt), not the project's whole list.
target_link_libraries(tuft_modeler
  PUBLIC tuft_vtk ${TUFT_VTK_MODELER_MODULES} VTK::IOImage Qt5::Widgets Threads::Threads
  PRIVATE tuft_warnings)
vtk_module_autoinit(TARGETS tuft_modeler MODULES ${TUFT_VTK_MODELER_MODULES})

add_executable(tuft-modeler main.cpp)
target_link_libraries(tuft-modeler PRIVATE tuft_modeler tuft_warnings)
target_compile_definitions(tuft-modeler PRIVATE TUFT_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS tuft-modeler MODULES ${TUFT_VTK_MODELER_MODULES})
