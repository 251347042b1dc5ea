# Benchmarks (issue 6, docs/performance.md): Google Benchmark programs, built by default:
# tuft_bench (the sweep, the bridge, the edits, the picks), tuft_bench_modeler (the modeler's
# rebuild after an edit, when the modeler is built) and tuft_bench_render (frame times, needs
# an X display). `make bench` (the `bench` target) runs them, the last one and the modeler's
# start-up time on a private Xvfb, and writes the raw results to <build>/bench/ (results.json,
# document.json, render.json, modeler.json) and the tables of docs/performance.md to
# <build>/bench/results.md.
find_package(benchmark REQUIRED)

file(GLOB TUFT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The render and the modeler benchmarks are programs of their own (below).
list(FILTER TUFT_BENCH_SOURCES EXCLUDE REGEX "/bench_(render|modeler)\\.cpp$")
add_executable(tuft_bench ${TUFT_BENCH_SOURCES})
target_link_libraries(tuft_bench PRIVATE tuft::vtk benchmark::benchmark_main tuft_warnings)
vtk_module_autoinit(TARGETS tuft_bench MODULES ${VTK_LIBRARIES})
# bench_spring.cpp reads the rigged sample.
target_compile_definitions(tuft_bench PRIVATE TUFT_BENCH_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/data/samples")

# Repetitions and medians: the machine is shared, so single runs are noise.
set(TUFT_BENCH_REPETITIONS 5 CACHE STRING "Repetitions of every benchmark in `make bench`")
set(TUFT_BENCH_OUT ${CMAKE_BINARY_DIR}/bench)
find_package(Python3 COMPONENTS Interpreter)
set(TUFT_BENCH_REPORT)
if(Python3_Interpreter_FOUND)
  set(TUFT_BENCH_REPORT COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report.py
    ${TUFT_BENCH_OUT}/results.json ${TUFT_BENCH_OUT}/results.md)
endif()
# The modeler's start-up is timed by running it (--quit-after-first-frame --timing) when it is
# built in this tree.
set(TUFT_BENCH_MODELER)
set(TUFT_BENCH_MODELER_TARGET)
if(TARGET tuft-modeler)
  set(TUFT_BENCH_MODELER $<TARGET_FILE:tuft-modeler>)
  set(TUFT_BENCH_MODELER_TARGET tuft-modeler)
endif()
# The modeler's rebuild after an edit (Document::change, no display), when the modeler is
# built in this tree.
set(TUFT_BENCH_DOCUMENT)
set(TUFT_BENCH_DOCUMENT_TARGET)
if(TARGET tuft_modeler)
  add_executable(tuft_bench_modeler bench_modeler.cpp)
  target_link_libraries(tuft_bench_modeler PRIVATE tuft_modeler benchmark::benchmark tuft_warnings)
  target_include_directories(tuft_bench_modeler PRIVATE ${TUFT_TEST_SOURCE_DIR}/support)
  vtk_module_autoinit(TARGETS tuft_bench_modeler MODULES ${VTK_LIBRARIES})
  set(TUFT_BENCH_DOCUMENT COMMAND tuft_bench_modeler
    --benchmark_repetitions=${TUFT_BENCH_REPETITIONS} --benchmark_report_aggregates_only=true
    --benchmark_out=${TUFT_BENCH_OUT}/document.json --benchmark_out_format=json)
  set(TUFT_BENCH_DOCUMENT_TARGET tuft_bench_modeler)
  add_test(NAME bench.modeler.smoke COMMAND tuft_bench_modeler --benchmark_min_time=0.001)
  set_tests_properties(bench.modeler.smoke PROPERTIES LABELS bench TIMEOUT 300)
endif()
add_custom_target(bench
  COMMAND ${CMAKE_COMMAND} -E make_directory ${TUFT_BENCH_OUT}
  COMMAND ${CMAKE_COMMAND} -E rm -f ${TUFT_BENCH_OUT}/results.json ${TUFT_BENCH_OUT}/render.json
    ${TUFT_BENCH_OUT}/modeler.json ${TUFT_BENCH_OUT}/document.json
  COMMAND tuft_bench --benchmark_repetitions=${TUFT_BENCH_REPETITIONS}
    --benchmark_report_aggregates_only=true
    --benchmark_out=${TUFT_BENCH_OUT}/results.json --benchmark_out_format=json
  ${TUFT_BENCH_DOCUMENT}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_display_benchmarks.sh ${TUFT_BENCH_OUT}
    ${TUFT_BENCH_REPETITIONS} $<TARGET_FILE:tuft_bench_render> ${TUFT_BENCH_MODELER}
  ${TUFT_BENCH_REPORT}
  DEPENDS tuft_bench tuft_bench_render ${TUFT_BENCH_MODELER_TARGET} ${TUFT_BENCH_DOCUMENT_TARGET}
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  USES_TERMINAL
  COMMENT "Running the benchmarks (results in ${TUFT_BENCH_OUT})")

# A smoke run of the small cases, so that the benchmark program keeps working; it asserts no
# timings (the machine is shared).
add_test(NAME bench.smoke
  COMMAND tuft_bench --benchmark_min_time=0.001
    "--benchmark_filter=/100/|/100$|Fill_Generate/|Edit_|Pick_(VtkCellPicker|HeadSurfaceFirstHit)/1")
set_tests_properties(bench.smoke PROPERTIES LABELS bench TIMEOUT 300)

# The render benchmark: its own program (it needs an X display; tuft_bench does not), with
# the shared inputs.
add_executable(tuft_bench_render bench_render.cpp bench_fixtures.cpp)
target_link_libraries(tuft_bench_render PRIVATE tuft::vtk benchmark::benchmark tuft_warnings)
vtk_module_autoinit(TARGETS tuft_bench_render MODULES ${VTK_LIBRARIES})
# One frame of each case on the fixture's Xvfb, so that the program keeps working; no timings.
add_test(NAME bench.render.smoke
  COMMAND ${TUFT_XVFB_DIR}/with-display.sh ${TUFT_XVFB_STATE} $<TARGET_FILE:tuft_bench_render>
    --benchmark_min_time=0.001)
set_tests_properties(bench.render.smoke PROPERTIES LABELS bench TIMEOUT 300)
tuft_require_display(bench.render.smoke)
