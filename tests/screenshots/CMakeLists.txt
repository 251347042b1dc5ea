# Screenshot tests: each sample rendered from the views that show its tufts, compared with
# tests/baselines/<name>.png. A new or changed picture is at
# <build>/Testing/Temporary/<name>.png; look at it before copying it into tests/baselines/.

set(samples ${TUFT_TEST_DATA_DIR}/samples)
set(projects ${TUFT_TEST_SOURCE_DIR}/cli/projects)

# The small project of the CLI tests: two tufts and their fill on the back of a sphere.
tuft_add_screenshot_test(NAME tiny-back PROJECT ${projects}/tiny.tuft.json VIEW back)

# The paper's Fig. 9: three strokes, each with two (d, p) settings, on the back of the head.
if(EXISTS ${samples}/fig9.tuft.json)
  foreach(view back right)
    tuft_add_screenshot_test(NAME fig9-${view} PROJECT ${samples}/fig9.tuft.json VIEW ${view})
  endforeach()
endif()

# The full anime bob from every side.
if(EXISTS ${samples}/anime-bob.tuft.json)
  foreach(view front back left right top three-quarter)
    tuft_add_screenshot_test(NAME anime-bob-${view} PROJECT ${samples}/anime-bob.tuft.json
      VIEW ${view})
  endforeach()
endif()

# The cel-shaded look (--style toon): flat colour bands and dark outlines of a fixed width in
# pixels around the hair and the head, as in the modeler's toon view.
if(EXISTS ${samples}/anime-bob.tuft.json)
  foreach(view three-quarter back)
    tuft_add_screenshot_test(NAME anime-bob-toon-${view} PROJECT ${samples}/anime-bob.tuft.json
      VIEW ${view} STYLE toon)
  endforeach()
endif()

# A hairstyle made mostly by fills (around, crown and neck tufts generated from 6 tufts).
if(EXISTS ${samples}/anime-fill.tuft.json)
  foreach(view back three-quarter)
    tuft_add_screenshot_test(NAME anime-fill-${view} PROJECT ${samples}/anime-fill.tuft.json
      VIEW ${view})
  endforeach()
endif()

# The paper's Fig. 11: the two base tufts of Fig. 10 filled with eight (mW, mU, mD) settings,
# seen from behind (data/samples/fig11a..h, made by tuft-make-fill-samples).
foreach(variant a b c d e f g h)
  if(EXISTS ${samples}/fig11${variant}.tuft.json)
    tuft_add_screenshot_test(NAME fig11${variant} PROJECT ${samples}/fig11${variant}.tuft.json
      VIEW back)
  endif()
endforeach()
