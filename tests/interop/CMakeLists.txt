# Interoperability: every sample written in every format, then read back by readers this
# project did not write (docs/interop.md):
#   interop.tools             installs VTK's Python wheel and the Khronos glTF validator into
#                             the build tree (setup-tools.sh), once; a fixture of the others
#   interop.<sample>.export   writes the sample in every format (run_exports.cmake)
#   interop.<sample>.vtk      the wheel's VTK reads .vtp/.ply/.obj/.stl (check_vtk.py read)
#   interop.<sample>.assimp   Assimp reads .gltf/.glb/.fbx/.obj (tuft-interop-read)
#   interop.<sample>.gltf-validator  zero errors in .gltf and .glb (validate-gltf.mjs)
#   osmesa.<sample>           arrays of .vtp/.ply, rendered through OSMesa with DISPLAY unset,
#                             compared with tests/baselines/osmesa-<sample>-{vtp,ply}.png
#   interop.<sample>.three-vrm  for the samples with spring bones: the --spring-bones .glb swung
#                             in three.js by three-vrm (three-vrm/swing.mjs) and the project by
#                             `tuft swing`, every joint compared at every frame
#                             (three-vrm/run_swing.cmake; docs/rig.md)
# Labels: interop (all of them), osmesa (the OSMesa ones and what they need).

find_package(assimp 5.2 REQUIRED)
find_program(TUFT_NODE node)

# The independent reader: Assimp's importers and nothing of ours.
add_executable(tuft-interop-read read_assimp.cpp)
target_link_libraries(tuft-interop-read PRIVATE assimp::assimp tuft_warnings)

set(tools ${CMAKE_BINARY_DIR}/interop-tools)
# VTK's wheel is in the Python tests' venv (tests/python/setup-venv.sh), installed once.
set(python_tools ${CMAKE_BINARY_DIR}/python-tools)
set(python ${python_tools}/venv/bin/python)
set(validator ${tools}/node)
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
set(temp ${CMAKE_BINARY_DIR}/Testing/Temporary)
set(here ${CMAKE_CURRENT_SOURCE_DIR})

add_test(NAME interop.tools COMMAND ${here}/setup-tools.sh ${tools} ${python_tools})
# The first run downloads the wheel (about 110 MB) and the validator.
set_tests_properties(interop.tools PROPERTIES FIXTURES_SETUP interop-tools
  LABELS "interop;osmesa" TIMEOUT 900)

file(GLOB samples CONFIGURE_DEPENDS ${TUFT_TEST_DATA_DIR}/samples/*.tuft.json)
foreach(project ${samples})
  get_filename_component(name ${project} NAME)
  string(REGEX REPLACE "\\.tuft\\.json$" "" name "${name}")
  # The head goes into one sample's files too, as its own node or with TuftId -1.
  set(with_head OFF)
  if(name STREQUAL "fig9")
    set(with_head ON)
  endif()
  # A sample whose settings have a rig is exported rigged (docs/rig.md): its scene files are
  # read back with their joints and skins, with the head too (under the head joint), and a
  # --spring-bones .glb of it is validated as well.
  file(READ ${project} text)
  string(JSON rig ERROR_VARIABLE no_rig GET "${text}" settings rig)
  if(no_rig)
    set(rig OFF)
  else()
    set(rig ON)
    set(with_head ON)
  endif()

  add_test(NAME interop.${name}.export
    COMMAND ${CMAKE_COMMAND} -DTUFT=$<TARGET_FILE:tuft> -DPROJECT=${project} -DOUT=${out}
      -DNAME=${name} -DWITH_HEAD=${with_head} -DRIG=${rig} -P ${here}/run_exports.cmake)
  set_tests_properties(interop.${name}.export PROPERTIES FIXTURES_SETUP interop-${name}
    LABELS "interop;osmesa" TIMEOUT 300)

  add_test(NAME interop.${name}.vtk COMMAND ${python} ${here}/check_vtk.py read ${out} ${name})
  add_test(NAME interop.${name}.assimp
    COMMAND ${CMAKE_COMMAND} -DREADER=$<TARGET_FILE:tuft-interop-read> -DOUT=${out}
      -DNAME=${name} -DWITH_HEAD=${with_head} -DRIG=${rig} -P ${here}/check_assimp.cmake)
  set(gltf_files ${out}/${name}.gltf ${out}/${name}.glb)
  if(with_head)
    list(APPEND gltf_files ${out}/${name}-head.gltf ${out}/${name}-head.glb)
  endif()
  if(rig)
    list(APPEND gltf_files ${out}/${name}-springs.glb)
  endif()
  add_test(NAME interop.${name}.gltf-validator
    COMMAND ${TUFT_NODE} ${here}/validate-gltf.mjs ${validator} ${gltf_files})
  # No X server: DISPLAY unset, the wheel's OSMesa window chosen.
  add_test(NAME osmesa.${name}
    COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY
      VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow
      ${python} ${here}/check_vtk.py osmesa ${out} ${name} ${PROJECT_SOURCE_DIR}/tests/baselines
      ${temp})

  set_tests_properties(interop.${name}.assimp PROPERTIES FIXTURES_REQUIRED interop-${name}
    LABELS interop TIMEOUT 300)
  set_tests_properties(interop.${name}.vtk interop.${name}.gltf-validator PROPERTIES
    FIXTURES_REQUIRED "interop-${name};interop-tools" LABELS interop TIMEOUT 300)
  set_tests_properties(osmesa.${name} PROPERTIES
    FIXTURES_REQUIRED "interop-${name};interop-tools" LABELS "interop;osmesa" TIMEOUT 300)
endforeach()

# Spring bones: what three-vrm does with the exported .glb against what `tuft swing` simulates,
# 120 frames (2 s) of the head rocking. The tolerance: docs/rig.md, "Checked against three-vrm".
foreach(name anime-bob-rig)
  set(project ${TUFT_TEST_DATA_DIR}/samples/${name}.tuft.json)
  if(NOT EXISTS ${project})
    continue()
  endif()
  add_test(NAME interop.${name}.three-vrm
    COMMAND ${CMAKE_COMMAND} -DTUFT=$<TARGET_FILE:tuft> -DNODE=${TUFT_NODE}
      -DTOOLS=${tools}/three-vrm -DHERE=${here}/three-vrm -DPROJECT=${project}
      -DOUT=${out}/three-vrm -DNAME=${name} -DFRAMES=120 -DTOLERANCE=1e-6
      -P ${here}/three-vrm/run_swing.cmake)
  set_tests_properties(interop.${name}.three-vrm PROPERTIES FIXTURES_REQUIRED interop-tools
    LABELS interop TIMEOUT 300)
endforeach()
