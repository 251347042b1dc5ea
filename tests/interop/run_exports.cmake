# Writes one sample in every format, for the interoperability tests that read the files back
# (the fixture of tests/interop/CMakeLists.txt). Called as
#   cmake -DTUFT=<tuft> -DPROJECT=<project> -DOUT=<folder> -DNAME=<name> [-DWITH_HEAD=ON] [-DRIG=ON] -P run_exports.cmake
# Writes OUT/NAME.info.json (`tuft info --json`), OUT/NAME.<ext> for every format, with
# WITH_HEAD also OUT/NAME-head.<ext> (--with-head) for .vtp, .gltf, .glb and .fbx, and with RIG
# (a project with a rig) OUT/NAME-springs.glb (--spring-bones --with-head).
file(MAKE_DIRECTORY "${OUT}")
file(GLOB old "${OUT}/${NAME}.*" "${OUT}/${NAME}-head.*" "${OUT}/${NAME}-springs.*")
if(old)
  file(REMOVE ${old})
endif()

function(run)
  execute_process(COMMAND "${TUFT}" ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out
    ERROR_VARIABLE err)
  string(REPLACE ";" " " shown "${ARGN}")
  message(STATUS "tuft ${shown}\n${out}${err}")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "tuft ${shown} failed with exit status ${status}: ${err}")
  endif()
endfunction()

execute_process(COMMAND "${TUFT}" info --json "${PROJECT}" RESULT_VARIABLE status
  OUTPUT_FILE "${OUT}/${NAME}.info.json" ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "tuft info --json ${PROJECT} failed: ${err}")
endif()
foreach(ext vtp ply obj stl gltf glb fbx)
  run(export "${PROJECT}" -o "${OUT}/${NAME}.${ext}")
endforeach()
if(WITH_HEAD)
  foreach(ext vtp gltf glb fbx)
    run(export "${PROJECT}" -o "${OUT}/${NAME}-head.${ext}" --with-head)
  endforeach()
endif()
if(RIG)
  run(export "${PROJECT}" -o "${OUT}/${NAME}-springs.glb" --spring-bones --with-head)
endif()
