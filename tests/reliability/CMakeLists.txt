# No work lost, and no memory errors (docs/reliability.md):
# - reliability.kill.save: save_victim saves two large projects in turn and is killed with
#   SIGKILL at random moments; after every kill the file is one of the two, whole.
# - reliability.kill.export.<format>: the same for `tuft export`: the target is absent or
#   complete, and only recognisable temporaries are ever left; for .gltf, two hairstyles
#   exported over each other, and the .gltf always names a .bin that holds its buffer.
# - sanitize.*: the AddressSanitizer + UndefinedBehaviorSanitizer tree (sanitize.cmake).
# - memcheck.*: the CLI under valgrind's memcheck (memcheck.cmake).

set(TUFT_KILL_SAVES 200 CACHE STRING "SIGKILLs of reliability.kill.save")
set(TUFT_KILL_EXPORTS 40 CACHE STRING "SIGKILLs of each reliability.kill.export.<format>")

add_executable(save_victim save_victim.cpp)
target_link_libraries(save_victim PRIVATE tuft::core tuft_warnings)
add_executable(kill_test kill_test.cpp)
target_link_libraries(kill_test PRIVATE tuft::core tuft_warnings)

set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
add_test(NAME reliability.kill.save
  COMMAND kill_test save $<TARGET_FILE:save_victim> ${scratch}/save ${TUFT_KILL_SAVES})
set_tests_properties(reliability.kill.save PROPERTIES LABELS reliability TIMEOUT 600)
foreach(format vtp obj gltf)
  add_test(NAME reliability.kill.export.${format}
    COMMAND kill_test export $<TARGET_FILE:tuft>
      ${TUFT_TEST_SOURCE_DIR}/hostile/projects/heads/sphere.obj ${scratch}/export-${format}
      ${TUFT_KILL_EXPORTS} .${format})
  set_tests_properties(reliability.kill.export.${format} PROPERTIES LABELS reliability
    TIMEOUT 600)
endforeach()

# --- Injected faults (docs/reliability.md, "Injected faults") -----------------------------------
# reliability.fault.<format>: `tuft` with fault_inject.so preloaded, its writes, fsyncs, closes,
# renames and large allocations failing on command: exit 1, one line naming the file and the
# system's reason, the old file (mode 0600) untouched and nothing left behind; with no thread
# startable it still succeeds. reliability.fulldisk: every format on a full 4 MiB tmpfs (skipped
# where no tmpfs can be mounted). Default tree only: the sanitizers have their own allocator
# and interpose the same calls.
if(NOT TUFT_SANITIZE)
  add_library(fault_inject MODULE fault_inject.c)
  target_link_libraries(fault_inject PRIVATE ${CMAKE_DL_LIBS})
  add_executable(fault_test fault_test.cpp)
  target_link_libraries(fault_test PRIVATE tuft_warnings)
  set(fault_projects ${TUFT_TEST_SOURCE_DIR}/cli/projects)
  set(fault_formats vtp ply obj stl gltf glb fbx tuft.json)
  foreach(format ${fault_formats} png)
    set(test reliability.fault.${format})
    set(args faults $<TARGET_FILE:tuft> $<TARGET_FILE:fault_inject> ${fault_projects}
      ${scratch}/fault ${format})
    if(format STREQUAL "png")
      add_test(NAME ${test} COMMAND ${TUFT_XVFB_DIR}/with-display.sh ${TUFT_XVFB_STATE}
        $<TARGET_FILE:fault_test> ${args})
      tuft_require_display(${test})
    else()
      add_test(NAME ${test} COMMAND fault_test ${args})
    endif()
    set_tests_properties(${test} PROPERTIES LABELS reliability TIMEOUT 300)
  endforeach()
  add_test(NAME reliability.fulldisk COMMAND fault_test fulldisk $<TARGET_FILE:tuft>
    ${fault_projects} ${scratch}/fulldisk ${fault_formats})
  set_tests_properties(reliability.fulldisk PROPERTIES LABELS reliability TIMEOUT 300
    SKIP_RETURN_CODE 77)
endif()

# --- The sanitizer tree ----------------------------------------------------------------------------
# sanitize_targets: what the sanitizer tree (preset "asan") builds for `make test`: libtuft, its
# VTK bridge and the CLI, their tests and the fuzz targets. Not the modeler, the
# benchmarks or the render tests: a second build of everything would double `make test`.
add_custom_target(sanitize_targets)
add_dependencies(sanitize_targets tuft tuft_unit_tests)
foreach(target tuft_vtk_tests fuzz_replay_project fuzz_replay_head_obj fuzz_replay_head_ply
    fuzz_replay_head_stl fuzz_replay_head_vtp fuzz_project fuzz_head_obj fuzz_head_ply
    fuzz_head_stl fuzz_head_vtp fuzz_replay_vtp_structure fuzz_replay_png_baseline
    fuzz_vtp_structure fuzz_png_baseline fuzz_replay_head_structure fuzz_head_structure)
  if(TARGET ${target})
    add_dependencies(sanitize_targets ${target})
  endif()
endforeach()

# sanitize.suite, in the tree `make test` runs (the preset "default" sets TUFT_SANITIZE_SUITE):
# builds the sanitizer tree when needed and runs there the tests of libtuft, the CLI, the
# hostile catalogue and the fuzz targets (sanitize.cmake). Left out, to keep `make test` short:
# the rendering tests (not built there), the kill tests (they test renames, not memory) and
# the CLI tests of the Fig. 11 variants b to h (the same code as variant a).
option(TUFT_SANITIZE_SUITE "Run the tests of the sanitizer tree (preset asan) as sanitize.suite" OFF)
set(TUFT_SANITIZE_TREE ${PROJECT_SOURCE_DIR}/build/asan CACHE PATH
  "The sanitizer tree that sanitize.suite builds and tests")
if(TUFT_SANITIZE_SUITE AND NOT TUFT_SANITIZE)
  cmake_host_system_information(RESULT cores QUERY NUMBER_OF_LOGICAL_CORES)
  add_test(NAME sanitize.suite COMMAND ${CMAKE_COMMAND}
    "-DSOURCE=${PROJECT_SOURCE_DIR}" "-DTREE=${TUFT_SANITIZE_TREE}" "-DJOBS=${cores}"
    "-DLABELS=^(unit|vtk|cli|hostile|fuzz)$"
    "-DEXCLUDE_LABELS=^(render|screenshot|memcheck|sanitize|reliability)$"
    "-DEXCLUDE=\\.render|\\.baseline\\.|^cli\\.fig11[b-h]\\."
    -P ${CMAKE_CURRENT_SOURCE_DIR}/sanitize.cmake)
  set_tests_properties(sanitize.suite PROPERTIES LABELS sanitize TIMEOUT 3000 RUN_SERIAL TRUE)
endif()

# --- valgrind's memcheck on the CLI ------------------------------------------------------------
# memcheck.<sample>.<command>: every command of the CLI on every sample under memcheck; any
# memory error or leak ("definitely lost") fails it. Suppressions (valgrind.supp) are for the
# dynamic loader and the GL driver only. Under memcheck a run takes 10 to 100 times as long,
# so `make test` runs the label "memcheck" only (the small project through every command and
# the bundled head once); the rest carries the label "memcheck-full" too and runs with
# `make memcheck` (test preset "memcheck").
find_program(TUFT_VALGRIND valgrind)
if(TUFT_VALGRIND AND NOT TUFT_SANITIZE)
  set(memcheck ${TUFT_VALGRIND} --tool=memcheck --error-exitcode=99 --leak-check=full
    --show-leak-kinds=definite --errors-for-leak-kinds=definite --num-callers=40
    --suppressions=${CMAKE_CURRENT_SOURCE_DIR}/valgrind.supp --gen-suppressions=all)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/memcheck)
  file(MAKE_DIRECTORY ${out})
  set(tiny ${TUFT_TEST_SOURCE_DIR}/cli/projects/tiny.tuft.json)
  file(GLOB samples CONFIGURE_DEPENDS ${TUFT_TEST_DATA_DIR}/samples/*.tuft.json)
  set(quick tiny.info tiny.export.vtp tiny.export.ply tiny.export.obj tiny.export.stl fig9.bake)
  foreach(project ${tiny} ${samples})
    get_filename_component(name ${project} NAME)
    string(REGEX REPLACE "\\.tuft\\.json$" "" name "${name}")
    set(commands info export.vtp export.ply export.obj export.stl render)
    if(NOT project STREQUAL tiny) # its head lies beside it (see tests/cli)
      list(APPEND commands bake)
    endif()
    foreach(command ${commands})
      set(test memcheck.${name}.${command})
      if(command STREQUAL "info")
        set(args info ${project})
      elseif(command STREQUAL "bake")
        set(args bake ${project} -o ${out}/${name}.baked.tuft.json)
      elseif(command STREQUAL "render")
        set(args render ${project} -o ${out}/${name}.png --size 160x120)
      else()
        string(REPLACE "export." "" format ${command})
        set(args export ${project} -o ${out}/${name}.${format})
      endif()
      set(labels memcheck)
      if(NOT "${name}.${command}" IN_LIST quick)
        list(APPEND labels memcheck-full)
      endif()
      if(command STREQUAL "render")
        add_test(NAME ${test} COMMAND ${TUFT_XVFB_DIR}/with-display.sh ${TUFT_XVFB_STATE}
          ${memcheck} $<TARGET_FILE:tuft> ${args})
        tuft_require_display(${test})
      else()
        add_test(NAME ${test} COMMAND ${memcheck} $<TARGET_FILE:tuft> ${args})
      endif()
      set_tests_properties(${test} PROPERTIES LABELS "${labels}" TIMEOUT 1200)
    endforeach()
  endforeach()
endif()
