# The test sanitize.suite (tests/reliability/CMakeLists.txt): builds the sanitizer tree (the
# preset "asan": clang, AddressSanitizer + UndefinedBehaviorSanitizer, the libFuzzer targets)
# if it is not built, then runs its tests of libtuft, the CLI, the hostile catalogue, the fuzz
# targets and the kill tests. `make test` has built the tree before ctest starts, so that
# here it only checks it is up to date.
#   SOURCE   the source tree
#   TREE     the sanitizer build tree
#   JOBS     parallel jobs for the build and the tests
#   LABELS   ctest label regex of the tests to run
#   EXCLUDE_LABELS  ctest label regex of tests left out (those whose programs are not built)
#   EXCLUDE  ctest name regex of tests left out
if(NOT EXISTS "${TREE}/CMakeCache.txt")
  execute_process(COMMAND ${CMAKE_COMMAND} --preset asan WORKING_DIRECTORY "${SOURCE}"
    RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "cannot configure the sanitizer tree ${TREE} (the preset \"asan\" needs "
      "clang-14 and libFuzzer: run ./setup.sh)")
  endif()
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${TREE}" --target sanitize_targets -j ${JOBS}
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the sanitizer tree ${TREE} does not build")
endif()

set(ENV{ASAN_OPTIONS} "detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:max_allocation_size_mb=4096:allocator_may_return_null=1")
set(ENV{UBSAN_OPTIONS} "print_stacktrace=1:halt_on_error=1")
set(ENV{LSAN_OPTIONS} "suppressions=${SOURCE}/tests/reliability/lsan.supp")
execute_process(COMMAND ${CMAKE_CTEST_COMMAND} --test-dir "${TREE}" -j ${JOBS}
    --output-on-failure --no-tests=error -L "${LABELS}" -LE "${EXCLUDE_LABELS}" -E "${EXCLUDE}"
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "tests fail under AddressSanitizer/UndefinedBehaviorSanitizer in ${TREE}")
endif()
