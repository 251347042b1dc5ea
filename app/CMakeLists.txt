add_subdirectory(cli)
add_subdirectory(tools)
add_subdirectory(modeler)

# `make run`: the modeler when it exists and a display is there, else a PNG from the CLI.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/run-sample.sh.in ${CMAKE_BINARY_DIR}/run-sample.sh @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
