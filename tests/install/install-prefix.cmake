# cmake -DBUILD=<build tree> -DSOURCE=<source tree> -DROOT=<scratch> -DPREFIX=<ROOT/prefix> -P install-prefix.cmake
# `cmake --install --strip` of the build tree into a fresh scratch prefix (as make install does); then what must be there is,
# and no installed CMake file or header names the source or the build tree.
cmake_minimum_required(VERSION 3.21)
file(REMOVE_RECURSE "${ROOT}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${PREFIX}" --strip
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${out}\n${err}")
endif()
include(GNUInstallDirs)
foreach(file
    bin/tuft bin/tuft-modeler
    share/tuft/heads/mannequin.ply share/tuft/heads/mannequin.json
    share/tuft/samples/anime-bob.tuft.json
    ${CMAKE_INSTALL_LIBDIR}/libtuft_core.a ${CMAKE_INSTALL_LIBDIR}/libtuft_vtk.a
    include/tuft/sweep.h include/tuft/vtk/writers.h
    ${CMAKE_INSTALL_LIBDIR}/cmake/tuft/tuftConfig.cmake
    ${CMAKE_INSTALL_LIBDIR}/cmake/tuft/tuftConfigVersion.cmake
    ${CMAKE_INSTALL_LIBDIR}/cmake/tuft/tuftCoreTargets.cmake
    ${CMAKE_INSTALL_LIBDIR}/cmake/tuft/tuftVtkTargets.cmake
    share/applications/io.github.tuft.modeler.desktop
    share/metainfo/io.github.tuft.modeler.metainfo.xml
    share/mime/packages/tuft.xml
    share/icons/hicolor/scalable/apps/io.github.tuft.modeler.svg
    share/icons/hicolor/48x48/apps/io.github.tuft.modeler.png
    share/man/man1/tuft.1 share/man/man1/tuft-modeler.1
    share/doc/tuft/LICENSE share/doc/tuft/README.md share/doc/tuft/docs/install.md)
  if(NOT EXISTS "${PREFIX}/${file}")
    message(SEND_ERROR "not installed: ${file}")
  endif()
endforeach()
file(GLOB_RECURSE texts "${PREFIX}/${CMAKE_INSTALL_LIBDIR}/cmake/*" "${PREFIX}/include/*"
  "${PREFIX}/share/applications/*" "${PREFIX}/share/metainfo/*" "${PREFIX}/share/man/*")
foreach(file IN LISTS texts)
  file(READ "${file}" text)
  foreach(tree "${SOURCE}" "${BUILD}")
    string(FIND "${text}" "${tree}" at)
    if(NOT at EQUAL -1)
      message(SEND_ERROR "${file} names ${tree}")
    endif()
  endforeach()
endforeach()
file(READ "${PREFIX}/${CMAKE_INSTALL_LIBDIR}/cmake/tuft/tuftCoreTargets.cmake" core_targets)
foreach(word tuft_warnings VTK Qt5 OpenMesh)
  string(FIND "${core_targets}" "${word}" at)
  if(NOT at EQUAL -1)
    message(SEND_ERROR "tuft::core's exported interface names ${word}")
  endif()
endforeach()
file(READ "${PREFIX}/${CMAKE_INSTALL_LIBDIR}/cmake/tuft/tuftVtkTargets.cmake" vtk_targets)
string(FIND "${vtk_targets}" "tuft_warnings" at)
if(NOT at EQUAL -1)
  message(SEND_ERROR "tuft::vtk's exported interface names tuft_warnings")
endif()
list(LENGTH texts count)
message(STATUS "installed into ${PREFIX}; ${count} CMake, header, desktop and man files name neither tree")
