# The committed data/heads/mannequin.* must be what tuft-make-head makes now: the tool runs
# into the build tree (a fixture), then tuft_compare_heads compares counts, bounds and metadata.
add_executable(tuft_compare_heads compare_heads.cpp)
target_link_libraries(tuft_compare_heads PRIVATE tuft::vtk nlohmann_json::nlohmann_json tuft_warnings)
vtk_module_autoinit(TARGETS tuft_compare_heads MODULES ${VTK_LIBRARIES})

set(TUFT_MADE_HEADS_DIR ${CMAKE_CURRENT_BINARY_DIR}/made)
add_test(NAME heads.mannequin.make COMMAND tuft-make-head ${TUFT_MADE_HEADS_DIR})
set_tests_properties(heads.mannequin.make PROPERTIES
  FIXTURES_SETUP tuft_made_mannequin LABELS heads)
tuft_add_is_current_test(NAME heads.mannequin.current FIXTURE tuft_made_mannequin LABELS heads
  COMMAND tuft_compare_heads ${TUFT_TEST_DATA_DIR}/heads ${TUFT_MADE_HEADS_DIR} mannequin)
