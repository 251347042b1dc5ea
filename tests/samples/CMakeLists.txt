# The bundled sample hairstyles are what their tool makes now: a change to the tool or to the
# head shows up here, and the samples are remade with `tuft-make-samples data/samples` and
# `tuft-make-fill-samples data/samples`.
set(out ${CMAKE_CURRENT_BINARY_DIR}/remade)
add_test(NAME samples.remake
  COMMAND ${CMAKE_COMMAND} -E make_directory ${out})
add_test(NAME samples.run-tool COMMAND $<TARGET_FILE:tuft-make-samples> ${out})
add_test(NAME samples.run-fill-tool COMMAND $<TARGET_FILE:tuft-make-fill-samples> ${out})
set_tests_properties(samples.remake PROPERTIES FIXTURES_SETUP samples-dir LABELS samples)
set_tests_properties(samples.run-tool samples.run-fill-tool PROPERTIES FIXTURES_REQUIRED samples-dir
  FIXTURES_SETUP samples-remade LABELS samples
  ENVIRONMENT "TUFT_DATA_DIR=${TUFT_TEST_DATA_DIR}")
foreach(sample fig9 anime-bob anime-bob-rig fig10-base fig11a fig11b fig11c fig11d fig11e fig11f fig11g
    fig11h anime-fill)
  tuft_add_is_current_test(NAME samples.${sample}-is-current FIXTURE samples-remade
    LABELS samples
    COMMITTED ${TUFT_TEST_DATA_DIR}/samples/${sample}.tuft.json REMADE ${out}/${sample}.tuft.json)
endforeach()
