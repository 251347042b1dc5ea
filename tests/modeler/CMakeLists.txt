# The modeler's QTest suite: the real main window driven by simulated input, under the
# private Xvfb of the "xvfb" fixture. Each test function is its own ctest entry.
find_package(Qt5 5.12 REQUIRED COMPONENTS Widgets Test)
set(CMAKE_AUTOMOC ON)

set(TUFT_MODELER_TEST_OUTPUT "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY ${TUFT_MODELER_TEST_OUTPUT})

# tuft_add_qtest_suite(<target> PREFIX <prefix> TESTS <source>... [SOURCES <source>...]
#                      LIBS <lib>... [LABELS <label>...])
# One QTest executable built from the TESTS files (each with its test classes) and SOURCES
# (their shared code and a main that runs the class owning the function it is given). Every
# test function becomes the ctest entry <prefix>.<function>, which runs the executable with
# that function's name on the fixture's X server (tuft_require_display). The functions are
# read from the TESTS files: the lines "  void <name>();" of their classes' private slots
# (initTestCase, cleanupTestCase, init and cleanup aside), so the classes declare nothing
# else that way; a name in two files is an error, since ctest entries must be unique.
# Keyboard shortcuts reach the active window only, and every test's window shares the one X
# server: the functions whose bodies wait for their window to be active (pressKey,
# qWaitForWindowActive) share the lock "active-window", so that no two of them take the
# activation from each other. Other tests' windows may still take it once, when they open.
function(tuft_add_qtest_suite target)
  cmake_parse_arguments(ARG "" "PREFIX" "TESTS;SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${target} ${ARG_TESTS} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} Qt5::Test tuft_warnings)
  target_include_directories(${target} PRIVATE ${TUFT_TEST_SOURCE_DIR}/support)
  target_compile_definitions(${target} PRIVATE
    TUFT_TEST_DATA_DIR="${TUFT_TEST_DATA_DIR}"
    TUFT_TEST_SOURCE_DIR="${TUFT_TEST_SOURCE_DIR}"
    TUFT_TEST_OUTPUT_DIR="${TUFT_MODELER_TEST_OUTPUT}")
  vtk_module_autoinit(TARGETS ${target} MODULES ${VTK_LIBRARIES})

  set(functions "")
  set(active_window "")
  foreach(source ${ARG_TESTS})
    get_filename_component(path ${source} ABSOLUTE)
    file(STRINGS ${path} slot_lines REGEX "^  void [a-zA-Z]+\\(\\);$")
    foreach(line ${slot_lines})
      string(REGEX REPLACE "^  void ([a-zA-Z]+)\\(\\);$" "\\1" name "${line}")
      if(name MATCHES "^(initTestCase|cleanupTestCase|init|cleanup)$")
        continue()
      endif()
      if(name IN_LIST functions)
        message(FATAL_ERROR "${target}: the test function ${name} is declared twice (${source})")
      endif()
      list(APPEND functions ${name})
    endforeach()
    # The functions that need the active window, read from the same file in order: each line
    # that waits for the activation belongs to the definition above it.
    file(STRINGS ${path} activation_lines
      REGEX "^void [A-Za-z]+::[a-zA-Z]+\\(\\) {$|pressKey\\(|qWaitForWindowActive\\(")
    set(current "")
    foreach(line ${activation_lines})
      if(line MATCHES "^void [A-Za-z]+::([a-zA-Z]+)\\(\\) {$")
        set(current ${CMAKE_MATCH_1})
      elseif(current AND NOT current IN_LIST active_window)
        list(APPEND active_window ${current})
      endif()
    endforeach()
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
  endforeach()

  foreach(name ${functions})
    add_test(NAME ${ARG_PREFIX}.${name}
      COMMAND ${TUFT_XVFB_DIR}/with-display.sh ${TUFT_XVFB_STATE}
        $<TARGET_FILE:${target}> ${name})
    set_tests_properties(${ARG_PREFIX}.${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 300)
    if(name IN_LIST active_window)
      set_tests_properties(${ARG_PREFIX}.${name} PROPERTIES RESOURCE_LOCK active-window)
    endif()
    tuft_require_display(${ARG_PREFIX}.${name})
  endforeach()
endfunction()

tuft_add_qtest_suite(tuft_modeler_tests PREFIX modeler
  TESTS
    test_modeler_drawing.cpp
    test_modeler_editing.cpp
    test_modeler_files.cpp
    test_modeler_fill_direction.cpp
    test_modeler_styles.cpp
    test_modeler_first_hour.cpp
    test_modeler_outside.cpp
    test_modeler_export_inputs.cpp
    test_modeler_keep_outside.cpp
    test_modeler_swing.cpp
    test_modeler_presets.cpp
    test_modeler_references.cpp
    test_modeler_symmetry.cpp
    test_modeler_selection.cpp
    test_modeler_groups.cpp
  SOURCES modeler_support.h modeler_support.cpp modeler_main.cpp
  LIBS tuft_modeler
  LABELS modeler)

# `tuft-modeler --help` and `--version` print and exit with no X display: run_cli_test.cmake
# (tests/cli) runs the modeler with DISPLAY unset and matches what it prints. Labelled modeler
# only: the sanitizer tree, whose suite runs the label cli, does not build the modeler.
foreach(option help version)
  if(option STREQUAL "help")
    set(expected "^Usage: [^\n]*tuft-modeler \\[options\\] \\[PROJECT\\]\n.*--no-recovery")
  else()
    set(expected "^tuft-modeler [0-9]+\\.[0-9]+")
  endif()
  add_test(NAME modeler.cli.${option}
    COMMAND ${CMAKE_COMMAND}
      "-DTUFT=$<TARGET_FILE:tuft-modeler>"
      "-DARGS=--${option}"
      "-DEXPECT_EXIT=0"
      "-DEXPECT_STDOUT=${expected}"
      "-DNO_DISPLAY=1"
      -P ${TUFT_TEST_SOURCE_DIR}/cli/run_cli_test.cmake)
  set_tests_properties(modeler.cli.${option} PROPERTIES LABELS modeler TIMEOUT 60)
endforeach()

# A scripted run (--screenshot) asks nothing: a project that cannot be opened is printed and
# ends it with status 2, no picture (it waited on a message box before).
add_test(NAME modeler.cli.screenshot-missing-project
  COMMAND ${CMAKE_COMMAND}
    "-DTUFT=$<TARGET_FILE:tuft-modeler>"
    "-DARGS=${TUFT_MODELER_TEST_OUTPUT}/no-such.tuft.json|--no-recovery|--screenshot|${TUFT_MODELER_TEST_OUTPUT}/no-such.png"
    "-DEXPECT_EXIT=2"
    "-DEXPECT_STDERR=tuft-modeler: [^\n]*no-such.tuft.json: no such file"
    "-DNO_FILE=${TUFT_MODELER_TEST_OUTPUT}/no-such.png"
    "-DERROR_PREFIX=tuft-modeler"
    "-DWITH_DISPLAY=${TUFT_XVFB_DIR}/with-display.sh"
    "-DXVFB_STATE=${TUFT_XVFB_STATE}"
    -P ${TUFT_TEST_SOURCE_DIR}/cli/run_cli_test.cmake)
set_tests_properties(modeler.cli.screenshot-missing-project PROPERTIES LABELS modeler TIMEOUT 60)
tuft_require_display(modeler.cli.screenshot-missing-project)
