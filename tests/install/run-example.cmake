# cmake -DEXAMPLE=<examples/NAME> -DNAME=<NAME> -DROOT=<scratch> -DPREFIX=<installed prefix>
#       -DGENERATOR=<generator> -DCXX=<compiler> -P run-example.cmake
# Configures, builds and runs one examples/ project against the installed CMake package only
# (a copy of its sources outside the trees, CMAKE_PREFIX_PATH the prefix), and checks what it
# prints. core-sweep must compile without VTK on its compile line.
cmake_minimum_required(VERSION 3.21)
set(work "${ROOT}/examples/${NAME}")
file(REMOVE_RECURSE "${work}")
file(COPY "${EXAMPLE}/" DESTINATION "${work}/src")

function(run)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${work}" OUTPUT_VARIABLE out
    ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} -S "${work}/src" -B "${work}/build" -G "${GENERATOR}"
  "-DCMAKE_CXX_COMPILER=${CXX}" "-DCMAKE_PREFIX_PATH=${PREFIX}" -DCMAKE_BUILD_TYPE=Release
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run(${CMAKE_COMMAND} --build "${work}/build")
file(READ "${work}/build/compile_commands.json" commands)
string(FIND "${commands}" "${PREFIX}/include" own)
if(own EQUAL -1)
  message(FATAL_ERROR "the compile line does not use the installed headers:\n${commands}")
endif()

if(NAME STREQUAL "core-sweep")
  string(TOLOWER "${commands}" lower)
  foreach(word vtk qt openmesh)
    string(FIND "${lower}" "${word}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "tuft::core brought ${word} onto the compile line:\n${commands}")
    endif()
  endforeach()
  run("${work}/build/core-sweep")
  set(expected "tufts 1 vertices 554 triangles 1104\n")
else()
  run("${work}/build/vtk-export" "${work}/tuft.vtp")
  set(expected "wrote ${work}/tuft.vtp: points 554 polygons 1104\n")
  file(READ "${work}/tuft.vtp" vtp LIMIT 200)
  if(NOT vtp MATCHES "<VTKFile type=\"PolyData\"")
    message(FATAL_ERROR "${work}/tuft.vtp is not VTK XML polydata: ${vtp}")
  endif()
endif()
if(NOT out STREQUAL expected)
  message(FATAL_ERROR "${NAME} printed \"${out}\", expected \"${expected}\"")
endif()
message(STATUS "${NAME}: ${out}")
