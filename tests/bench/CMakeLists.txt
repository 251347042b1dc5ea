# Benchmarks (issue 6, docs/performance.md): one Google Benchmark program, built by default;
# `make bench` (the `bench` target) runs it and writes the raw results to
# <build>/bench/results.json, and the table of docs/performance.md to <build>/bench/results.md.
find_package(benchmark REQUIRED)

file(GLOB TUFT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tuft_bench ${TUFT_BENCH_SOURCES})
target_link_libraries(tuft_bench PRIVATE tuft::vtk benchmark::benchmark_main tuft_warnings)
vtk_module_autoinit(TARGETS tuft_bench MODULES ${VTK_LIBRARIES})

# Repetitions and medians: the machine is shared, so single runs are noise.
set(TUFT_BENCH_REPETITIONS 5 CACHE STRING "Repetitions of every benchmark in `make bench`")
set(TUFT_BENCH_OUT ${CMAKE_BINARY_DIR}/bench)
find_package(Python3 COMPONENTS Interpreter)
set(TUFT_BENCH_REPORT)
if(Python3_Interpreter_FOUND)
  set(TUFT_BENCH_REPORT COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report.py
    ${TUFT_BENCH_OUT}/results.json ${TUFT_BENCH_OUT}/results.md)
endif()
add_custom_target(bench
  COMMAND ${CMAKE_COMMAND} -E make_directory ${TUFT_BENCH_OUT}
  COMMAND tuft_bench --benchmark_repetitions=${TUFT_BENCH_REPETITIONS}
    --benchmark_report_aggregates_only=true
    --benchmark_out=${TUFT_BENCH_OUT}/results.json --benchmark_out_format=json
  ${TUFT_BENCH_REPORT}
  DEPENDS tuft_bench
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  USES_TERMINAL
  COMMENT "Running the benchmarks (results in ${TUFT_BENCH_OUT})")

# A smoke run of the small cases, so that the benchmark program keeps working; it asserts no
# timings (the machine is shared).
add_test(NAME bench.smoke
  COMMAND tuft_bench --benchmark_min_time=0.001
    "--benchmark_filter=/100/|/100$|Fill_Generate/|Edit_|Pick_(VtkCellPicker|HeadSurfaceFirstHit)/1")
set_tests_properties(bench.smoke PROPERTIES LABELS bench TIMEOUT 300)
