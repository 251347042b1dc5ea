# `make package` (the `package` target of the build tree): a .deb of everything `cmake --install`
# puts under the prefix, at /usr, made from the binaries already built. Its dependencies come
# from dpkg-shlibdeps; packaging/debian/prepare.cmake adds what Debian policy asks of a package
# (copyright, compressed changelog and man pages). docs/install.md lists lintian's findings.
set(TUFT_PACKAGE_MAINTAINER "The tuft authors <tuft@example.org>" CACHE STRING
  "The Maintainer field of the .deb")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME tuft)
set(CPACK_PACKAGE_VENDOR "The tuft authors")
set(CPACK_PACKAGE_CONTACT "${TUFT_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "modeler for non-photorealistic 3D hair made of tufts")
set(CPACK_PACKAGE_DESCRIPTION "tuft models anime-style hair as tufts, the way the paper
\"NPR Hair Modeling by Controlling the Shape of Tufts\" describes: each tuft
is a stroke of control points planted on a head and swept into a tube
that swells from the root and narrows to the tip, and a generator fills
the gap between two tufts with interpolated tufts.
.
This package holds the desktop modeler tuft-modeler, the command-line
tool tuft (export to VTP, PLY, OBJ, STL, glTF and FBX, render, inspect,
bake), the bundled mannequin head and sample hairstyles, and the static
libraries with their headers and CMake package (find_package(tuft)).")
set(CPACK_PACKAGE_FILE_NAME "tuft_${PROJECT_VERSION}_amd64")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_DIRECTORY "${PROJECT_BINARY_DIR}/package")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${TUFT_PROJECT_URL}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# What a program built against the installed CMake package needs besides this package.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libglm-dev, nlohmann-json3-dev, libvtk9-dev, libassimp-dev")
set(CPACK_PRE_BUILD_SCRIPTS "${PROJECT_SOURCE_DIR}/packaging/debian/prepare.cmake")
set(CPACK_TUFT_SOURCE_DIR "${PROJECT_SOURCE_DIR}")
set(CPACK_TUFT_DOCDIR "${CMAKE_INSTALL_DOCDIR}")
set(CPACK_TUFT_MANDIR "${CMAKE_INSTALL_MANDIR}")
include(CPack)
