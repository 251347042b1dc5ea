# One CMake function per kind of test.
include(GoogleTest)
find_package(GTest REQUIRED)

set(TUFT_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/data")
set(TUFT_TEST_SOURCE_DIR "${PROJECT_SOURCE_DIR}/tests")

# --- The private X server of the tests that render ---

set(TUFT_XVFB_DIR "${TUFT_TEST_SOURCE_DIR}/xvfb")
# Where the fixture keeps the display number, the server's pid and its log.
set(TUFT_XVFB_STATE "${CMAKE_BINARY_DIR}/Testing/xvfb")

# tuft_add_xvfb_fixture()
# Defines, once per build tree, the ctest fixture "xvfb": a private Xvfb started before the
# first test that renders and stopped after the last (tests/xvfb/start.sh, stop.sh). Without
# Xvfb installed it falls back to the $DISPLAY the tests run under (a desktop, xvfb-run).
function(tuft_add_xvfb_fixture)
  get_property(defined GLOBAL PROPERTY TUFT_XVFB_FIXTURE_DEFINED)
  if(defined)
    return()
  endif()
  set_property(GLOBAL PROPERTY TUFT_XVFB_FIXTURE_DEFINED TRUE)
  add_test(NAME xvfb.start COMMAND ${TUFT_XVFB_DIR}/start.sh ${TUFT_XVFB_STATE})
  add_test(NAME xvfb.stop COMMAND ${TUFT_XVFB_DIR}/stop.sh ${TUFT_XVFB_STATE})
  set_tests_properties(xvfb.start PROPERTIES FIXTURES_SETUP xvfb LABELS "xvfb" TIMEOUT 60)
  set_tests_properties(xvfb.stop PROPERTIES FIXTURES_CLEANUP xvfb LABELS "xvfb" TIMEOUT 60)
endfunction()

# tuft_require_display(<test>...)
# Makes tests run with the fixture's X server. The command itself must go through
# tests/xvfb/with-display.sh (tuft_add_cli_test DISPLAY and tuft_add_screenshot_test do), or
# read the display from $TUFT_TEST_XVFB_STATE/display (the GoogleTest render tests do).
function(tuft_require_display)
  tuft_add_xvfb_fixture()
  # Appended, so that fixtures and environment the tests already have are kept.
  set_property(TEST ${ARGN} APPEND PROPERTY FIXTURES_REQUIRED xvfb)
  set_property(TEST ${ARGN} APPEND PROPERTY ENVIRONMENT "TUFT_TEST_XVFB_STATE=${TUFT_XVFB_STATE}")
endfunction()

# --- GoogleTest executables ---

# tuft_add_gtest(<target> <sources>... LIBS <libs>... [LABELS <labels>...] [DISPLAY])
# A GoogleTest executable; every TEST becomes its own ctest entry with LABELS. Without DISPLAY
# the executable lists its tests after each build (gtest_discover_tests). With DISPLAY, for
# tests that open a render window, every entry requires the "xvfb" fixture and finds its
# display through $TUFT_TEST_XVFB_STATE (tuft_require_display); these tests are found in the
# sources at configure time (gtest_add_tests), so that the properties, a list of labels
# among them, can be set on them like on any other test.
function(tuft_add_gtest target)
  cmake_parse_arguments(ARG "DISPLAY" "" "LIBS;LABELS" ${ARGN})
  add_executable(${target} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main tuft_warnings)
  target_include_directories(${target} PRIVATE ${TUFT_TEST_SOURCE_DIR}/support)
  target_compile_definitions(${target} PRIVATE
    TUFT_TEST_DATA_DIR="${TUFT_TEST_DATA_DIR}"
    TUFT_TEST_SOURCE_DIR="${TUFT_TEST_SOURCE_DIR}")
  if(ARG_DISPLAY)
    gtest_add_tests(TARGET ${target} SOURCES ${ARG_UNPARSED_ARGUMENTS} TEST_LIST tests)
    set_tests_properties(${tests} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 120)
    tuft_require_display(${tests})
  else()
    gtest_discover_tests(${target}
      PROPERTIES LABELS "${ARG_LABELS}"
      DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# --- Tests that run the `tuft` program ---

# tuft_add_cli_test(NAME <name> ARGS <arg>... [EXPECT_EXIT <code>] [EXPECT_STDERR <regex>]
#                   [EXPECT_STDOUT <regex>] [NO_FILE <path>...] [EXPECT_FILE <path>...]
#                   [DISPLAY] [NO_DISPLAY] [LABELS <label>...])
# Runs the built `tuft` with ARGS (through tests/cli/run_cli_test.cmake) and checks its exit
# status (default 0), that stdout/stderr match the regexes, and that each NO_FILE path does
# not exist afterwards (nor a temporary file beside it) and each EXPECT_FILE path does and is
# not empty. Both kinds of path are removed before the run, so a file left by an earlier run
# cannot pass the check. With exit status 1 or 2, stderr must be exactly one line starting
# "tuft: ". DISPLAY runs it with the fixture's X server; NO_DISPLAY with DISPLAY unset.
# ARGS must not contain "|" (the list separator on the way to the script).
function(tuft_add_cli_test)
  cmake_parse_arguments(ARG "DISPLAY;NO_DISPLAY" "NAME;EXPECT_EXIT;EXPECT_STDERR;EXPECT_STDOUT"
    "ARGS;NO_FILE;EXPECT_FILE;LABELS" ${ARGN})
  if(NOT ARG_NAME)
    message(FATAL_ERROR "tuft_add_cli_test: NAME is required")
  endif()
  if(NOT DEFINED ARG_EXPECT_EXIT)
    set(ARG_EXPECT_EXIT 0)
  endif()
  string(REPLACE ";" "|" args "${ARG_ARGS}")
  string(REPLACE ";" "|" no_file "${ARG_NO_FILE}")
  string(REPLACE ";" "|" expect_file "${ARG_EXPECT_FILE}")
  set(display_wrapper "")
  if(ARG_DISPLAY)
    set(display_wrapper "${TUFT_XVFB_DIR}/with-display.sh")
  endif()
  add_test(NAME ${ARG_NAME}
    COMMAND ${CMAKE_COMMAND}
      "-DTUFT=$<TARGET_FILE:tuft>"
      "-DARGS=${args}"
      "-DEXPECT_EXIT=${ARG_EXPECT_EXIT}"
      "-DEXPECT_STDERR=${ARG_EXPECT_STDERR}"
      "-DEXPECT_STDOUT=${ARG_EXPECT_STDOUT}"
      "-DNO_FILE=${no_file}"
      "-DEXPECT_FILE=${expect_file}"
      "-DWITH_DISPLAY=${display_wrapper}"
      "-DXVFB_STATE=${TUFT_XVFB_STATE}"
      "-DNO_DISPLAY=${ARG_NO_DISPLAY}"
      -P ${TUFT_TEST_SOURCE_DIR}/cli/run_cli_test.cmake)
  set(labels cli ${ARG_LABELS})
  set_tests_properties(${ARG_NAME} PROPERTIES LABELS "${labels}" TIMEOUT 300)
  if(ARG_DISPLAY)
    tuft_require_display(${ARG_NAME})
  endif()
endfunction()

# --- Screenshot tests ---

# tuft_add_screenshot_test(NAME <name> PROJECT <file> [VIEW <view>] [SIZE <WxH>]
#                          [THRESHOLD <t>] [STYLE <style>])
# Renders PROJECT with `tuft render` (--style STYLE when given) to
# Testing/Temporary/<name>.png (always written) and
# compares it with tests/baselines/<name>.png (vtkTesting's legacy metric, default threshold
# 0.15). A missing baseline fails with a message saying where the new picture is: look at it,
# then copy it into tests/baselines/.
function(tuft_add_screenshot_test)
  cmake_parse_arguments(ARG "" "NAME;PROJECT;VIEW;SIZE;THRESHOLD;STYLE" "" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_PROJECT)
    message(FATAL_ERROR "tuft_add_screenshot_test: NAME and PROJECT are required")
  endif()
  if(NOT ARG_VIEW)
    set(ARG_VIEW three-quarter)
  endif()
  if(NOT ARG_SIZE)
    set(ARG_SIZE 400x400)
  endif()
  if(NOT ARG_THRESHOLD)
    set(ARG_THRESHOLD 0.15)
  endif()
  set(style_args "")
  if(ARG_STYLE)
    set(style_args --style ${ARG_STYLE})
  endif()
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/Testing/Temporary)
  add_test(NAME screenshot.${ARG_NAME}
    COMMAND ${TUFT_XVFB_DIR}/with-display.sh ${TUFT_XVFB_STATE}
      $<TARGET_FILE:tuft> render ${ARG_PROJECT}
      -o ${CMAKE_BINARY_DIR}/Testing/Temporary/${ARG_NAME}.png
      --view ${ARG_VIEW} --size ${ARG_SIZE} ${style_args}
      --baseline ${PROJECT_SOURCE_DIR}/tests/baselines/${ARG_NAME}.png
      --threshold ${ARG_THRESHOLD})
  set_tests_properties(screenshot.${ARG_NAME} PROPERTIES LABELS "screenshot" TIMEOUT 300)
  tuft_require_display(screenshot.${ARG_NAME})
endfunction()

# --- Tests that committed files are what their tools make now ---

# tuft_add_is_current_test(NAME <name> FIXTURE <fixture> [LABELS <label>...]
#                          {COMMITTED <file> REMADE <file> | COMMAND <command>...})
# Checks that a file committed to the repository is what its tool makes now. The fixture
# FIXTURE (defined by the caller) runs the tool into the build tree. COMMITTED and REMADE are
# compared byte for byte (cmake -E compare_files); COMMAND is a comparison of its own
# (exit status 0 when the committed data is current), for data that is not compared byte
# for byte. A failure means that the tool makes something else now: where that is meant,
# remake the committed file with the tool and look at the change before committing it.
function(tuft_add_is_current_test)
  cmake_parse_arguments(ARG "" "NAME;FIXTURE;COMMITTED;REMADE" "LABELS;COMMAND" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_FIXTURE)
    message(FATAL_ERROR "tuft_add_is_current_test: NAME and FIXTURE are required")
  endif()
  if(ARG_COMMAND AND NOT ARG_COMMITTED AND NOT ARG_REMADE)
    set(command ${ARG_COMMAND})
  elseif(ARG_COMMITTED AND ARG_REMADE AND NOT ARG_COMMAND)
    set(command ${CMAKE_COMMAND} -E compare_files ${ARG_COMMITTED} ${ARG_REMADE})
  else()
    message(FATAL_ERROR "tuft_add_is_current_test(${ARG_NAME}): give COMMITTED and REMADE, or COMMAND")
  endif()
  add_test(NAME ${ARG_NAME} COMMAND ${command})
  set_tests_properties(${ARG_NAME} PROPERTIES FIXTURES_REQUIRED ${ARG_FIXTURE} LABELS "${ARG_LABELS}")
endfunction()
