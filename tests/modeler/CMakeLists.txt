# The modeler's QTest suite: the real main window driven by simulated input, under the
# private Xvfb of the "xvfb" fixture. Each test function is its own ctest entry.
find_package(Qt5 5.12 REQUIRED COMPONENTS Widgets Test)
set(CMAKE_AUTOMOC ON)

set(TUFT_MODELER_TEST_OUTPUT "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY ${TUFT_MODELER_TEST_OUTPUT})

add_executable(tuft_modeler_tests test_modeler.cpp)
target_link_libraries(tuft_modeler_tests PRIVATE tuft_modeler Qt5::Test tuft_warnings)
target_include_directories(tuft_modeler_tests PRIVATE ${TUFT_TEST_SOURCE_DIR}/support)
target_compile_definitions(tuft_modeler_tests PRIVATE
  TUFT_TEST_DATA_DIR="${TUFT_TEST_DATA_DIR}"
  TUFT_TEST_SOURCE_DIR="${TUFT_TEST_SOURCE_DIR}"
  TUFT_TEST_OUTPUT_DIR="${TUFT_MODELER_TEST_OUTPUT}")
vtk_module_autoinit(TARGETS tuft_modeler_tests MODULES ${VTK_LIBRARIES})

# The test functions, read from the private slots of the test class.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/test_modeler.cpp slot_lines REGEX "^  void [a-zA-Z]+\\(\\);$")
set(functions "")
foreach(line ${slot_lines})
  string(REGEX REPLACE "^  void ([a-zA-Z]+)\\(\\);$" "\\1" name "${line}")
  if(NOT name MATCHES "^(initTestCase|cleanupTestCase|init|cleanup)$")
    list(APPEND functions ${name})
  endif()
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS test_modeler.cpp)

foreach(name ${functions})
  add_test(NAME modeler.${name}
    COMMAND ${TUFT_XVFB_DIR}/with-display.sh ${TUFT_XVFB_STATE}
      $<TARGET_FILE:tuft_modeler_tests> ${name})
  set_tests_properties(modeler.${name} PROPERTIES LABELS "modeler" TIMEOUT 300)
  tuft_require_display(modeler.${name})
endforeach()
