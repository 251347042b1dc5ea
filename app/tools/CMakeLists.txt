# The program that made data/heads/mannequin.* (run `tuft-make-head data/heads` to remake it).
add_executable(tuft-make-head make_head.cpp)
target_link_libraries(tuft-make-head PRIVATE tuft::vtk tuft_warnings)
vtk_module_autoinit(TARGETS tuft-make-head MODULES ${VTK_LIBRARIES})
