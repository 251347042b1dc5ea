include(${PROJECT_SOURCE_DIR}/cmake/TuftTesting.cmake)

# libtuft (no VTK): one GoogleTest binary, one ctest entry per test case.
file(GLOB TUFT_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
tuft_add_gtest(tuft_unit_tests ${TUFT_UNIT_TESTS} LIBS tuft::core OpenMeshCore LABELS unit)

if(TUFT_BUILD_VTK)
  file(GLOB TUFT_VTK_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vtk/*.cpp)
  # Tests that open a render window get their own binary with the Xvfb fixture.
  list(FILTER TUFT_VTK_TESTS EXCLUDE REGEX "/test_render\\.cpp$")
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/vtk/test_render.cpp)
    tuft_add_gtest(tuft_render_tests vtk/test_render.cpp LIBS tuft::vtk LABELS vtk render DISPLAY)
    vtk_module_autoinit(TARGETS tuft_render_tests MODULES ${VTK_LIBRARIES})
  endif()
  if(TUFT_VTK_TESTS)
    tuft_add_gtest(tuft_vtk_tests ${TUFT_VTK_TESTS} LIBS tuft::vtk OpenMeshCore LABELS vtk)
    vtk_module_autoinit(TARGETS tuft_vtk_tests MODULES ${VTK_LIBRARIES})
  endif()
  foreach(dir cli screenshots bench samples heads modeler fuzz hostile reliability interop styles install python)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
