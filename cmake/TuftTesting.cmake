# One CMake function per kind of test.
include(GoogleTest)
find_package(GTest REQUIRED)

set(TUFT_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/data")
set(TUFT_TEST_SOURCE_DIR "${PROJECT_SOURCE_DIR}/tests")

# tuft_add_gtest(<target> <sources>... LIBS <libs>... [LABELS <labels>...])
# A GoogleTest executable; every TEST becomes its own ctest entry.
function(tuft_add_gtest target)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS" ${ARGN})
  add_executable(${target} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main tuft_warnings)
  target_include_directories(${target} PRIVATE ${TUFT_TEST_SOURCE_DIR}/support)
  target_compile_definitions(${target} PRIVATE
    TUFT_TEST_DATA_DIR="${TUFT_TEST_DATA_DIR}"
    TUFT_TEST_SOURCE_DIR="${TUFT_TEST_SOURCE_DIR}")
  gtest_discover_tests(${target}
    PROPERTIES LABELS "${ARG_LABELS}"
    DISCOVERY_TIMEOUT 60)
endfunction()
