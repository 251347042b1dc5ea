# Runs the `tuft` program once and checks what it did; called by tuft_add_cli_test
# (cmake/TuftTesting.cmake) as `cmake -D... -P run_cli_test.cmake`. Lists arrive joined by "|".
#   TUFT           the program
#   ARGS           its arguments
#   EXPECT_EXIT    expected exit status
#   EXPECT_STDOUT  regex stdout must match (optional)
#   EXPECT_STDERR  regex stderr must match (optional)
#   NO_FILE        paths that must not exist afterwards (nor ".<name>.tmp-*" beside them)
#   EXPECT_FILE    paths that must exist afterwards and not be empty
#   WITH_DISPLAY   tests/xvfb/with-display.sh when the run needs the fixture's X server
#   XVFB_STATE     the fixture's state folder
#   NO_DISPLAY     true: run with DISPLAY unset
#   ERROR_PREFIX   the program's name in its one-line errors ("tuft" when unset)

string(REPLACE "|" ";" args "${ARGS}")
string(REPLACE "|" ";" no_files "${NO_FILE}")
string(REPLACE "|" ";" expect_files "${EXPECT_FILE}")

# A file left by an earlier run must not pass the checks.
foreach(path IN LISTS no_files expect_files)
  file(REMOVE "${path}")
endforeach()

set(command "${TUFT}" ${args})
if(WITH_DISPLAY)
  set(command "${WITH_DISPLAY}" "${XVFB_STATE}" ${command})
  # A Qt program warns on stderr without a runtime folder of its own (mode 0700).
  set(runtime "${XVFB_STATE}/runtime")
  file(MAKE_DIRECTORY "${runtime}")
  file(CHMOD "${runtime}" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
  set(ENV{XDG_RUNTIME_DIR} "${runtime}")
endif()
if(NOT ERROR_PREFIX)
  set(ERROR_PREFIX tuft)
endif()
if(NO_DISPLAY)
  set(command "${CMAKE_COMMAND}" -E env --unset=DISPLAY ${command})
endif()

string(REPLACE ";" " " shown "${command}")
message(STATUS "running: ${shown}")
execute_process(COMMAND ${command}
  RESULT_VARIABLE status
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
message(STATUS "exit status: ${status}")
message(STATUS "stdout:\n${out}")
message(STATUS "stderr:\n${err}")

set(failures "")
if(NOT "${status}" STREQUAL "${EXPECT_EXIT}")
  string(APPEND failures "\n  exit status ${status}, expected ${EXPECT_EXIT}")
endif()
if(NOT "${EXPECT_STDOUT}" STREQUAL "" AND NOT out MATCHES "${EXPECT_STDOUT}")
  string(APPEND failures "\n  stdout does not match \"${EXPECT_STDOUT}\"")
endif()
if(NOT "${EXPECT_STDERR}" STREQUAL "" AND NOT err MATCHES "${EXPECT_STDERR}")
  string(APPEND failures "\n  stderr does not match \"${EXPECT_STDERR}\"")
endif()
# The error contract of the program: one line, "tuft: <message>".
if("${EXPECT_EXIT}" STREQUAL "1" OR "${EXPECT_EXIT}" STREQUAL "2")
  if(NOT err MATCHES "^${ERROR_PREFIX}: [^\n]+\n$")
    string(APPEND failures "\n  stderr is not one line starting \"${ERROR_PREFIX}: \"")
  endif()
endif()
foreach(path IN LISTS no_files)
  if(EXISTS "${path}")
    string(APPEND failures "\n  ${path} exists, it should not")
  endif()
  get_filename_component(folder "${path}" DIRECTORY)
  get_filename_component(name "${path}" NAME)
  file(GLOB leftovers "${folder}/.${name}.tmp-*")
  if(leftovers)
    string(APPEND failures "\n  temporary files left: ${leftovers}")
    file(REMOVE ${leftovers})
  endif()
endforeach()
foreach(path IN LISTS expect_files)
  if(NOT EXISTS "${path}")
    string(APPEND failures "\n  ${path} was not written")
  else()
    file(SIZE "${path}" size)
    if(size EQUAL 0)
      string(APPEND failures "\n  ${path} is empty")
    endif()
  endif()
endforeach()

if(failures)
  message(FATAL_ERROR "tuft ${ARGS}:${failures}")
endif()
