file(GLOB TUFT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tuft ${TUFT_CLI_SOURCES})
target_link_libraries(tuft PRIVATE tuft_vtk CLI11::CLI11 tuft_warnings)
vtk_module_autoinit(TARGETS tuft MODULES ${TUFT_VTK_BRIDGE_PUBLIC_MODULES} ${TUFT_VTK_BRIDGE_PRIVATE_MODULES})
# `tuft info --json` prints through nlohmann::json; `tuft --version` prints the project version.
target_link_libraries(tuft PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(tuft PRIVATE TUFT_VERSION="${PROJECT_VERSION}")
