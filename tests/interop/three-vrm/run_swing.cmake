# The oracle test of the spring bones (docs/rig.md, "Checked against three-vrm"): PROJECT
# exported with --spring-bones, its .glb swung by three-vrm in Node (swing.mjs --check: the
# tips move and stay outside the head's colliders) and the project swung by `tuft swing`, the
# two compared joint by joint at every frame (compare.mjs) within TOLERANCE metres.
# cmake -DTUFT=... -DNODE=... -DTOOLS=<three-vrm folder> -DHERE=<this folder> -DPROJECT=...
#   -DOUT=<folder> -DNAME=... -DFRAMES=N -DTOLERANCE=M -P run_swing.cmake
foreach(var TUFT NODE TOOLS HERE PROJECT OUT NAME FRAMES TOLERANCE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_swing.cmake: ${var} is not set")
  endif()
endforeach()
file(MAKE_DIRECTORY ${OUT})
set(glb ${OUT}/${NAME}-spring.glb)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${ARGN}\n${out}${err}")
  endif()
  message(STATUS "${what}: ${err}")
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE ${glb})
run("tuft export --spring-bones" ${TUFT} export ${PROJECT} -o ${glb} --spring-bones)
run("three-vrm (swing.mjs)" ${NODE} ${HERE}/swing.mjs ${TOOLS} ${glb} --frames ${FRAMES} --check)
file(WRITE ${OUT}/${NAME}-three-vrm.json "${out}")
run("tuft swing" ${TUFT} swing ${PROJECT} --frames ${FRAMES} --json)
file(WRITE ${OUT}/${NAME}-tuft.json "${out}")
run("compare.mjs" ${NODE} ${HERE}/compare.mjs ${OUT}/${NAME}-three-vrm.json ${OUT}/${NAME}-tuft.json
  ${TOLERANCE})
message(STATUS "${out}")
