# Fuzz targets of the loaders (docs/reliability.md, "Fuzzing"). Each target is one
# LLVMFuzzerTestOneInput: fuzz_project.cpp (tuft::parseProject) and fuzz_head.cpp compiled once
# per head format (tuft::vtk::readHeadFile on a .obj, .ply, .stl or .vtp file). Two builds:
#
# - Always, with any compiler: fuzz_replay_<target>, the same function with replay_main.cpp's
#   main(). ctest fuzz.replay.<target> feeds it every seed and every input of a fixed finding
#   (regressions/<target>/), so each `make test` replays them. fuzz.open.<target> feeds it the
#   inputs of findings not fixed yet (open/<target>/); it is disabled until they are, and the
#   inputs then move to regressions/.
# - With -DTUFT_FUZZ=ON (clang only; the presets "asan" and "fuzz"): fuzz_<target>, a libFuzzer
#   program with AddressSanitizer and UndefinedBehaviorSanitizer, and ctest fuzz.run.<target>,
#   a short real fuzzing run (TUFT_FUZZ_SECONDS) from the seeds. What it finds is written to
#   findings/<target>/ in the build tree.

option(TUFT_FUZZ "Build the libFuzzer targets (clang with libFuzzer; needs TUFT_SANITIZE)" OFF)
set(TUFT_FUZZ_SECONDS 5 CACHE STRING "Seconds of each fuzz.run.<target> test when TUFT_FUZZ_RUNS is 0")
# A set number of runs from a set random seed and a fresh corpus folder makes fuzz.run.<target>
# the same test in every `make test`: it passes or fails on every machine alike. The preset
# "fuzz" (`make fuzz`) sets it to 0 and fuzzes for TUFT_FUZZ_SECONDS, keeping what it learns.
set(TUFT_FUZZ_RUNS 10000 CACHE STRING "Runs of each fuzz.run.<target> test (0: run for TUFT_FUZZ_SECONDS)")

set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(hostile_projects ${TUFT_TEST_SOURCE_DIR}/hostile/projects)

# Seeds: the shipped samples and test projects, the hostile catalogue, and small meshes of
# every variant of each format (corpus/, made by make_seeds.cpp).
set(seeds_project ${fuzz_dir}/corpus/project ${TUFT_TEST_DATA_DIR}/samples
  ${TUFT_TEST_SOURCE_DIR}/cli/projects ${hostile_projects})
foreach(format obj ply stl vtp)
  set(seeds_head_${format} ${fuzz_dir}/corpus/head_${format} ${hostile_projects}/heads)
endforeach()
# The structure-aware .vtp target's seeds are choices, not files (fuzz_vtp_structure.cpp); the
# baseline target's are pictures: small ones of every PNG variant, the hostile baselines and
# the screenshot baselines.
set(seeds_vtp_structure ${fuzz_dir}/corpus/vtp_structure)
set(seeds_head_structure ${fuzz_dir}/corpus/head_structure)
set(seeds_png_baseline ${fuzz_dir}/corpus/png_baseline ${TUFT_TEST_SOURCE_DIR}/hostile/readers
  ${TUFT_TEST_SOURCE_DIR}/baselines)

if(TUFT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TUFT_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
      "configure with CC=clang-14 CXX=clang++-14 or the preset \"fuzz\"")
  endif()
  if(NOT TUFT_SANITIZE)
    message(FATAL_ERROR "TUFT_FUZZ needs TUFT_SANITIZE=ON (fuzzing without ASan and UBSan "
      "finds only crashes)")
  endif()
  # Coverage feedback from our own code; Debian's VTK is built without it.
  target_compile_options(tuft_core PRIVATE -fsanitize=fuzzer-no-link)
  target_compile_options(tuft_vtk PRIVATE -fsanitize=fuzzer-no-link)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/found ${CMAKE_CURRENT_BINARY_DIR}/findings)
endif()

# tuft_fuzz_target(<name> SOURCE <files>... LIBS <libs>... [DEFINITIONS <defs>...] [RUNS <n>])
# RUNS: the runs of fuzz.run.<name> when TUFT_FUZZ_RUNS asks for a fixed number (default
# TUFT_FUZZ_RUNS), for a target whose every run is slow.
function(tuft_fuzz_target name)
  cmake_parse_arguments(ARG "" "RUNS" "SOURCE;LIBS;DEFINITIONS" ${ARGN})
  set(runs ${TUFT_FUZZ_RUNS})
  if(ARG_RUNS AND TUFT_FUZZ_RUNS GREATER 0)
    set(runs ${ARG_RUNS})
  endif()
  set(seeds ${seeds_${name}})
  # Inputs of earlier findings, kept as they were found (see regressions/README.md).
  set(regressions "")
  if(IS_DIRECTORY ${fuzz_dir}/regressions/${name})
    set(regressions ${fuzz_dir}/regressions/${name})
  endif()

  add_executable(fuzz_replay_${name} ${ARG_SOURCE} ${fuzz_dir}/replay_main.cpp)
  target_link_libraries(fuzz_replay_${name} PRIVATE ${ARG_LIBS} tuft_warnings)
  target_compile_definitions(fuzz_replay_${name} PRIVATE ${ARG_DEFINITIONS})
  add_test(NAME fuzz.replay.${name} COMMAND fuzz_replay_${name} ${seeds} ${regressions})
  set_tests_properties(fuzz.replay.${name} PROPERTIES LABELS "fuzz" TIMEOUT 300)
  if(IS_DIRECTORY ${fuzz_dir}/open/${name})
    # Open findings (docs/reliability.md, "Findings"): they crash or exhaust the memory until
    # their fix is made; enable the test with the fix.
    add_test(NAME fuzz.open.${name} COMMAND fuzz_replay_${name} ${fuzz_dir}/open/${name})
    set_tests_properties(fuzz.open.${name} PROPERTIES LABELS "fuzz" TIMEOUT 300 DISABLED TRUE)
  endif()

  if(TUFT_FUZZ)
    add_executable(fuzz_${name} ${ARG_SOURCE})
    target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS} tuft_warnings)
    target_compile_definitions(fuzz_${name} PRIVATE ${ARG_DEFINITIONS})
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    # New inputs go to found/<name> in the build tree (the first folder): emptied before each
    # run of the fixed-runs test, kept from run to run of the timed one; the seeds are read
    # only. A crash, a leak or an exhausted memory fails the test and
    # writes its input to findings/<name>/ (not a corpus folder, so that the next run starts
    # afresh rather than on it).
    set(found ${CMAKE_CURRENT_BINARY_DIR}/found/${name})
    set(findings ${CMAKE_CURRENT_BINARY_DIR}/findings/${name})
    file(MAKE_DIRECTORY ${found} ${findings})
    # Allocations beyond what the machine has fail as they do outside the sanitizer (with
    # ASAN_OPTIONS allocator_may_return_null=1, set by sanitize.cmake and the presets) instead of
    # ending the run: sizes read from inside a file's data can ask for any amount, and
    # readHeadFile turns the failure into a refusal. What is allocated and used still counts
    # against -rss_limit_mb.
    set(common -rss_limit_mb=2048 -malloc_limit_mb=4096 -timeout=20 -print_final_stats=1
      -dict=${fuzz_dir}/dict/${name}.dict -artifact_prefix=${findings}/)
    if(TUFT_FUZZ_RUNS GREATER 0)
      add_test(NAME fuzz.run.${name}
        COMMAND sh -c "rm -rf \"$0\" && mkdir -p \"$0\" && exec \"$@\"" ${found}
          $<TARGET_FILE:fuzz_${name}> -seed=1 -runs=${runs} ${common}
          ${found} ${seeds} ${regressions})
      set(timeout 900)
    else()
      add_test(NAME fuzz.run.${name}
        COMMAND fuzz_${name} -max_total_time=${TUFT_FUZZ_SECONDS} ${common}
          ${found} ${seeds} ${regressions})
      math(EXPR timeout "${TUFT_FUZZ_SECONDS} + 300")
    endif()
    set_tests_properties(fuzz.run.${name} PROPERTIES LABELS "fuzz" TIMEOUT ${timeout}
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${TUFT_TEST_SOURCE_DIR}/reliability/lsan.supp")
  endif()
endfunction()

tuft_fuzz_target(project SOURCE ${fuzz_dir}/fuzz_project.cpp LIBS tuft::core)
foreach(format obj ply stl vtp)
  tuft_fuzz_target(head_${format} SOURCE ${fuzz_dir}/fuzz_head.cpp LIBS tuft::vtk
    DEFINITIONS TUFT_FUZZ_HEAD_EXTENSION=".${format}")
  vtk_module_autoinit(TARGETS fuzz_replay_head_${format} MODULES ${VTK_LIBRARIES})
  if(TUFT_FUZZ)
    vtk_module_autoinit(TARGETS fuzz_head_${format} MODULES ${VTK_LIBRARIES})
  endif()
endforeach()

# Readers bounded before they allocate (docs/reliability.md, "Readers"): the .vtp reader on
# files built from the input's choices (nesting, attributes, counts, components, appended
# data), with readAndUseHead of fuzz_head.cpp; and the baseline pictures of `render --baseline`.
find_package(ZLIB REQUIRED)
tuft_fuzz_target(vtp_structure SOURCE ${fuzz_dir}/fuzz_vtp_structure.cpp ${fuzz_dir}/fuzz_head.cpp
  LIBS tuft::vtk ZLIB::ZLIB DEFINITIONS TUFT_FUZZ_HEAD_EXTENSION=".vtp" TUFT_FUZZ_HEAD_NO_ENTRY
  RUNS 500)
tuft_fuzz_target(png_baseline SOURCE ${fuzz_dir}/fuzz_png_baseline.cpp LIBS tuft::vtk RUNS 2000)
# The OBJ and PLY readers on heads built from the input's choices, checked against the values
# written (fuzz_head_structure.cpp).
tuft_fuzz_target(head_structure SOURCE ${fuzz_dir}/fuzz_head_structure.cpp LIBS tuft::vtk)
foreach(name vtp_structure png_baseline head_structure)
  vtk_module_autoinit(TARGETS fuzz_replay_${name} MODULES ${VTK_LIBRARIES})
  if(TUFT_FUZZ)
    vtk_module_autoinit(TARGETS fuzz_${name} MODULES ${VTK_LIBRARIES})
  endif()
endforeach()

# The generator of the head seeds (corpus/head_*); run by hand when the variants change:
#   cmake --build <build> --target fuzz_make_seeds && <build>/tests/fuzz/fuzz_make_seeds tests/fuzz/corpus
add_executable(fuzz_make_seeds EXCLUDE_FROM_ALL ${fuzz_dir}/make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE tuft::vtk tuft_warnings)
vtk_module_autoinit(TARGETS fuzz_make_seeds MODULES ${VTK_LIBRARIES})

