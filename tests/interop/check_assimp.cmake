# Reads one sample's .gltf, .glb, .fbx and .obj back with Assimp (tuft-interop-read) and
# checks the numbers of points and triangles against `tuft info --json`. Called as
#   cmake -DREADER=<tuft-interop-read> -DOUT=<folder> -DNAME=<name> [-DWITH_HEAD=ON] [-DRIG=ON] -P check_assimp.cmake
# With RIG (a project with a rig, exported rigged) the scene files are checked with their
# joints and skins too (tuft-interop-read --rig).
# In .gltf/.glb/.fbx every ring has one more point, the copy on the texture seam
# (scene_export.h), so they hold points + rings; .obj holds the points as they are. OBJ and FBX
# keep their attributes per face corner, so those are read with --join.
file(READ "${OUT}/${NAME}.info.json" info)
string(JSON points GET "${info}" points)
string(JSON triangles GET "${info}" triangles)
string(JSON rings GET "${info}" rings)
string(JSON tufts GET "${info}" totalTufts)
string(JSON headPoints GET "${info}" head points)
string(JSON headTriangles GET "${info}" head triangles)
math(EXPR scenePoints "${points} + ${rings}")

set(gltf_rig "")
set(fbx_rig "")
if(RIG)
  set(gltf_rig --rig gltf)
  set(fbx_rig --rig fbx)
endif()

set(failures "")
function(check file)
  execute_process(COMMAND "${READER}" "${OUT}/${file}" ${ARGN} RESULT_VARIABLE status
    OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${out}${err}")
  if(NOT status EQUAL 0)
    set(failures "${failures}\n  ${file}: ${out}${err}" PARENT_SCOPE)
  endif()
endfunction()

foreach(ext gltf glb)
  check(${NAME}.${ext} --points ${scenePoints} --triangles ${triangles} --tufts ${tufts}
    ${gltf_rig})
endforeach()
check(${NAME}.fbx --join --points ${scenePoints} --triangles ${triangles} --tufts ${tufts}
  ${fbx_rig})
check(${NAME}.obj --join --points ${points} --triangles ${triangles})
if(WITH_HEAD)
  math(EXPR withHeadPoints "${scenePoints} + ${headPoints}")
  math(EXPR withHeadTriangles "${triangles} + ${headTriangles}")
  foreach(ext gltf glb)
    check(${NAME}-head.${ext} --points ${withHeadPoints} --triangles ${withHeadTriangles}
      --tufts ${tufts} --head ${gltf_rig})
  endforeach()
  # FBX keeps a point per distinct position; a head's vertices are distinct, so joining the
  # face corners gives them back.
  check(${NAME}-head.fbx --join --points ${withHeadPoints} --triangles ${withHeadTriangles}
    --tufts ${tufts} --head ${fbx_rig})
endif()
if(failures)
  message(FATAL_ERROR "Assimp read back something else than was written:${failures}")
endif()
