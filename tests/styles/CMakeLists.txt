# Tuft styles (docs/styles.md): the samplers and the styled hairstyle, rendered and compared
# with tests/baselines/<name>.png, and the tool that made them checked to make them still.
# A new or changed picture is at <build>/Testing/Temporary/<name>.png; look at it before
# copying it into tests/baselines/.

set(samples ${TUFT_TEST_DATA_DIR}/samples)

# Cross-sections end-on (two rows of five locks turned towards the camera behind the head).
tuft_add_screenshot_test(NAME styles-shapes-back PROJECT ${samples}/styles-shapes.tuft.json
  VIEW back SIZE 500x500)
# Twisted ribbons hanging down the back.
tuft_add_screenshot_test(NAME styles-twists-back PROJECT ${samples}/styles-twists.tuft.json
  VIEW back SIZE 500x500)
# Waves, spirals, a tip curl and profile curves: from behind, and from the side, where a
# spiral shows its turns.
foreach(view back right)
  tuft_add_screenshot_test(NAME styles-curls-${view} PROJECT ${samples}/styles-curls.tuft.json
    VIEW ${view} SIZE 500x500)
endforeach()
# The styled anime hairstyle.
foreach(view three-quarter back)
  tuft_add_screenshot_test(NAME styles-hairstyle-${view}
    PROJECT ${samples}/styles-hairstyle.tuft.json VIEW ${view})
endforeach()

# The committed samples are what tuft-make-style-samples makes now.
set(out ${CMAKE_CURRENT_BINARY_DIR}/remade)
add_test(NAME styles.samples-dir COMMAND ${CMAKE_COMMAND} -E make_directory ${out})
add_test(NAME styles.run-tool COMMAND $<TARGET_FILE:tuft-make-style-samples> ${out})
set_tests_properties(styles.samples-dir PROPERTIES FIXTURES_SETUP styles-samples-dir
  LABELS "samples;styles")
set_tests_properties(styles.run-tool PROPERTIES FIXTURES_REQUIRED styles-samples-dir
  FIXTURES_SETUP styles-samples-remade LABELS "samples;styles"
  ENVIRONMENT "TUFT_DATA_DIR=${TUFT_TEST_DATA_DIR}")
foreach(sample styles-shapes styles-twists styles-curls styles-hairstyle)
  tuft_add_is_current_test(NAME styles.${sample}-is-current FIXTURE styles-samples-remade
    LABELS samples styles
    COMMITTED ${samples}/${sample}.tuft.json REMADE ${out}/${sample}.tuft.json)
endforeach()
