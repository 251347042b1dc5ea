# cmake -DTOOL=<tuft-make-icon> -DOUTPUT=<svg> -DCOMMITTED=<packaging/icons/...svg> -P check-icon.cmake
# The committed icon is what tuft-make-icon makes today (packaging/icons/make-icons.sh).
cmake_minimum_required(VERSION 3.21)
execute_process(COMMAND "${TOOL}" "${OUTPUT}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${TOOL} failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUTPUT}" "${COMMITTED}"
  RESULT_VARIABLE differ)
if(differ)
  message(FATAL_ERROR "${COMMITTED} is not what ${TOOL} makes (${OUTPUT}): run packaging/icons/make-icons.sh")
endif()
