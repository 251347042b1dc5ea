# The program that made data/heads/mannequin.* (run `tuft-make-head data/heads` to remake it).
add_executable(tuft-make-head make_head.cpp)
target_link_libraries(tuft-make-head PRIVATE tuft_vtk ${TUFT_VTK_TOOLS_MODULES} tuft_warnings)
vtk_module_autoinit(TARGETS tuft-make-head MODULES ${TUFT_VTK_TOOLS_MODULES})

# The program that made data/samples/fig9.tuft.json and anime-bob.tuft.json
# (run `tuft-make-samples data/samples` to remake them).
add_executable(tuft-make-samples make_samples.cpp)
target_link_libraries(tuft-make-samples PRIVATE tuft_vtk ${TUFT_VTK_TOOLS_MODULES} tuft_warnings)

# The program that made data/samples/fig10-base, fig11a..h and anime-fill.tuft.json
# (run `tuft-make-fill-samples data/samples` to remake them).
add_executable(tuft-make-fill-samples make_fill_samples.cpp)
target_link_libraries(tuft-make-fill-samples PRIVATE tuft_vtk ${TUFT_VTK_TOOLS_MODULES} tuft_warnings)

# The program that made data/samples/styles-shapes, styles-curls and styles-hairstyle.tuft.json
# (run `tuft-make-style-samples data/samples` to remake them; docs/styles.md).
add_executable(tuft-make-style-samples make_style_samples.cpp)
target_link_libraries(tuft-make-style-samples PRIVATE tuft_vtk ${TUFT_VTK_TOOLS_MODULES} tuft_warnings)

# The program that made packaging/icons/io.github.tuft.modeler.svg, the modeler's icon, from
# the core's stroke and profile (packaging/icons/make-icons.sh remakes it and its PNG sizes).
add_executable(tuft-make-icon make_icon.cpp)
target_link_libraries(tuft-make-icon PRIVATE tuft_core tuft_warnings)
