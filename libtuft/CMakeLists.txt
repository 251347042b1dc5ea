# libtuft: the VTK-free geometry core. Public headers use only the standard library and GLM.
file(GLOB TUFT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB TUFT_CORE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/tuft/*.h)

add_library(tuft_core ${TUFT_CORE_SOURCES} ${TUFT_CORE_HEADERS})
add_library(tuft::core ALIAS tuft_core)
target_include_directories(tuft_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tuft_core
  PUBLIC glm::glm
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads $<BUILD_INTERFACE:tuft_warnings>)
target_compile_definitions(tuft_core PUBLIC GLM_FORCE_XYZW_ONLY)
target_compile_features(tuft_core PUBLIC cxx_std_17)
# Installed as tuft::core (cmake/TuftInstall.cmake): libtuft_core.a.
set_target_properties(tuft_core PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME core
  OUTPUT_NAME tuft_core)
# The sweep is the hot loop of every edit: optimised fully whatever the build type's level
# (GCC's -O2 leaves its short fixed loops scalar; errno is never read).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/sweep.cpp src/sweep_sampler.cpp src/sweep_tube.cpp
    PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")
endif()
