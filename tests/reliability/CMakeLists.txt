# No work lost, and no memory errors (docs/reliability.md):
# - reliability.kill.save: save_victim saves two large projects in turn and is killed with
#   SIGKILL at random moments; after every kill the file is one of the two, whole.
# - reliability.kill.export.<format>: the same for `tuft export`: the target is absent or
#   complete, and only recognisable temporaries are ever left.
# - sanitize.*: the AddressSanitizer + UndefinedBehaviorSanitizer tree (sanitize.cmake).
# - memcheck.*: the CLI under valgrind's memcheck (memcheck.cmake).

set(TUFT_KILL_SAVES 200 CACHE STRING "SIGKILLs of reliability.kill.save")
set(TUFT_KILL_EXPORTS 60 CACHE STRING "SIGKILLs of each reliability.kill.export.<format>")

add_executable(save_victim save_victim.cpp)
target_link_libraries(save_victim PRIVATE tuft::core tuft_warnings)
add_executable(kill_test kill_test.cpp)
target_link_libraries(kill_test PRIVATE tuft::core tuft_warnings)

set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
add_test(NAME reliability.kill.save
  COMMAND kill_test save $<TARGET_FILE:save_victim> ${scratch}/save ${TUFT_KILL_SAVES})
set_tests_properties(reliability.kill.save PROPERTIES LABELS reliability TIMEOUT 600)
foreach(format vtp obj)
  add_test(NAME reliability.kill.export.${format}
    COMMAND kill_test export $<TARGET_FILE:tuft>
      ${TUFT_TEST_SOURCE_DIR}/hostile/projects/heads/sphere.obj ${scratch}/export-${format}
      ${TUFT_KILL_EXPORTS} .${format})
  set_tests_properties(reliability.kill.export.${format} PROPERTIES LABELS reliability
    TIMEOUT 600)
endforeach()
