# Install rules (GNUInstallDirs), the exported CMake package `find_package(tuft)` with the
# components core and vtk, the desktop integration, the man pages, and `make package` (a .deb
# through CPack). docs/install.md says what goes where and why.
include(CMakePackageConfigHelpers)

set(TUFT_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/tuft")
set(TUFT_PACKAGING_DIR "${PROJECT_SOURCE_DIR}/packaging")

# --- the libraries, their headers and the CMake package -----------------------------------

# One export set per component, like F3D's and pmp-library's: tuftCoreTargets.cmake needs no
# VTK, so a program using only tuft::core finds the package without VTK installed.
install(TARGETS tuft_core EXPORT tuftCoreTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/libtuft/include/tuft
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(EXPORT tuftCoreTargets NAMESPACE tuft:: DESTINATION ${TUFT_INSTALL_CMAKEDIR})
set(TUFT_PACKAGE_COMPONENTS core)

if(TARGET tuft_vtk)
  install(TARGETS tuft_vtk EXPORT tuftVtkTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/libtuft/vtk/include/tuft
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
  install(EXPORT tuftVtkTargets NAMESPACE tuft:: DESTINATION ${TUFT_INSTALL_CMAKEDIR})
  list(APPEND TUFT_PACKAGE_COMPONENTS vtk)
  # The VTK modules tuftConfig.cmake asks for: the bridge's own, public and private (a static
  # library's private dependencies are linked by its users).
  set(TUFT_CONFIG_VTK_COMPONENTS "")
  foreach(module ${TUFT_VTK_BRIDGE_PUBLIC_MODULES} ${TUFT_VTK_BRIDGE_PRIVATE_MODULES})
    string(REPLACE "VTK::" "" module "${module}")
    list(APPEND TUFT_CONFIG_VTK_COMPONENTS ${module})
  endforeach()
  list(JOIN TUFT_CONFIG_VTK_COMPONENTS " " TUFT_CONFIG_VTK_COMPONENTS)
endif()

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tuftConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/tuftConfig.cmake
  INSTALL_DESTINATION ${TUFT_INSTALL_CMAKEDIR})
# 0.x: a new minor version may break the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/tuftConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/tuftConfig.cmake
  ${PROJECT_BINARY_DIR}/cmake/tuftConfigVersion.cmake
  DESTINATION ${TUFT_INSTALL_CMAKEDIR})

if(NOT TARGET tuft OR NOT TARGET tuft-modeler)
  return()
endif()

# --- the programs and their data -----------------------------------------------------------

# Unstripped, the programs' debug information names the source files; `cmake --install
# --strip` (make install, the .deb) leaves no source or build path in them.
install(TARGETS tuft tuft-modeler RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${TUFT_DATA_DIR}/heads ${TUFT_DATA_DIR}/samples
  DESTINATION ${TUFT_INSTALL_DATADIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE
  DESTINATION ${CMAKE_INSTALL_DOCDIR})
file(GLOB TUFT_DOC_PAGES ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES ${TUFT_DOC_PAGES} DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/images DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

# --- man pages: tuft.1 from the program's own --help, so that it never goes stale ---------

set(TUFT_MAN_DIR "${PROJECT_BINARY_DIR}/share/man/man1")
add_custom_command(OUTPUT ${TUFT_MAN_DIR}/tuft.1
  COMMAND ${CMAKE_COMMAND} -DTUFT=$<TARGET_FILE:tuft> -DOUTPUT=${TUFT_MAN_DIR}/tuft.1
    -DVERSION=${PROJECT_VERSION} -P ${TUFT_PACKAGING_DIR}/man/make-tuft-man.cmake
  DEPENDS tuft ${TUFT_PACKAGING_DIR}/man/make-tuft-man.cmake
  COMMENT "Writing the tuft(1) man page from tuft --help")
# tuft-modeler.1: the hand-written page with the options of `tuft-modeler --help`.
add_custom_command(OUTPUT ${TUFT_MAN_DIR}/tuft-modeler.1
  COMMAND ${CMAKE_COMMAND} -DMODELER=$<TARGET_FILE:tuft-modeler>
    -DTEMPLATE=${TUFT_PACKAGING_DIR}/man/tuft-modeler.1.in -DOUTPUT=${TUFT_MAN_DIR}/tuft-modeler.1
    -DVERSION=${PROJECT_VERSION} -P ${TUFT_PACKAGING_DIR}/man/make-modeler-man.cmake
  DEPENDS tuft-modeler ${TUFT_PACKAGING_DIR}/man/tuft-modeler.1.in
    ${TUFT_PACKAGING_DIR}/man/make-modeler-man.cmake
  COMMENT "Writing the tuft-modeler(1) man page from tuft-modeler --help")
add_custom_target(tuft_man ALL DEPENDS ${TUFT_MAN_DIR}/tuft.1 ${TUFT_MAN_DIR}/tuft-modeler.1)
install(FILES ${TUFT_MAN_DIR}/tuft.1 ${TUFT_MAN_DIR}/tuft-modeler.1
  DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# --- desktop integration: menu entry, icon, MIME type, AppStream ---------------------------

set(TUFT_PROJECT_URL "https://tuft.example.org" CACHE STRING
  "Where the project is published: the homepage of the AppStream file and the .deb, and the base of the screenshot's URL")
set(TUFT_APP_ID "io.github.tuft.modeler")
install(FILES ${TUFT_PACKAGING_DIR}/desktop/${TUFT_APP_ID}.desktop
  DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
configure_file(${TUFT_PACKAGING_DIR}/desktop/${TUFT_APP_ID}.metainfo.xml.in
  ${PROJECT_BINARY_DIR}/share/metainfo/${TUFT_APP_ID}.metainfo.xml @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/share/metainfo/${TUFT_APP_ID}.metainfo.xml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${TUFT_PACKAGING_DIR}/desktop/tuft.xml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
install(FILES ${TUFT_PACKAGING_DIR}/icons/${TUFT_APP_ID}.svg
  DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
foreach(size 16 32 48 64 128 256)
  install(FILES ${TUFT_PACKAGING_DIR}/icons/${size}/${TUFT_APP_ID}.png
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()

# --- make package: a .deb -------------------------------------------------------------------

include(${PROJECT_SOURCE_DIR}/cmake/TuftPackage.cmake)
