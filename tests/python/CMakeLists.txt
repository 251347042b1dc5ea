# The Python package (python/, docs/python.md), built by pip into a venv of this build tree
# and tested with pytest against the `tuft` command-line tool:
#   python.setup     the venv and `pip install ./python` (setup-venv.sh); a fixture of the rest
#   python.samples   every sample: `tuft info --json`'s counts, the .vtp's arrays bit for bit
#   python.edits     edits from Python, saved and swept, against the CLI on the saved file
#   python.errors    bad values raise the file format's messages, as the CLI says them
#   python.heads     head files by path (OBJ, binary and ASCII PLY, transforms) as the CLI reads
#                    them, broken PLY refused
#   python.render    the PyVista example renders a sample offscreen through OSMesa
# Label: python.

set(tools ${CMAKE_BINARY_DIR}/python-tools)
set(python ${tools}/venv/bin/python)
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)

add_test(NAME python.setup COMMAND ${here}/setup-venv.sh ${tools} ${PROJECT_SOURCE_DIR})
# The first run downloads the wheels (VTK's is about 110 MB) and compiles the core.
set_tests_properties(python.setup PROPERTIES FIXTURES_SETUP python-venv LABELS python
  TIMEOUT 900)

foreach(suite samples edits errors heads render)
  add_test(NAME python.${suite}
    COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY
      VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow PYTHONDONTWRITEBYTECODE=1
      TUFT_CLI=$<TARGET_FILE:tuft> TUFT_TEST_DATA=${TUFT_TEST_DATA_DIR} TUFT_TEST_OUT=${out}
      TUFT_TEST_TEMPORARY=${CMAKE_BINARY_DIR}/Testing/Temporary
      ${python} -m pytest -q -p no:cacheprovider ${here}/test_${suite}.py)
  set_tests_properties(python.${suite} PROPERTIES FIXTURES_REQUIRED python-venv LABELS python
    TIMEOUT 300)
endforeach()
