# The installed software (docs/install.md), label "install": `cmake --install` into a scratch
# prefix outside both trees, the installed programs with both trees hidden, the examples/
# projects built against the installed CMake package, the desktop files, the man pages, the
# icon, and the .deb (built from the binaries already built, checked with lintian, unpacked
# into a throw-away root).
if(NOT TUFT_INSTALL OR TUFT_SANITIZE OR NOT TARGET tuft-modeler)
  return()
endif()
string(MD5 tree_hash "${CMAKE_BINARY_DIR}")
string(SUBSTRING "${tree_hash}" 0 10 tree_hash)
set(TUFT_INSTALL_TEST_ROOT "/tmp/tuft-install-test-${tree_hash}")
set(prefix "${TUFT_INSTALL_TEST_ROOT}/prefix")
set(here "${CMAKE_CURRENT_SOURCE_DIR}")

add_test(NAME install.prefix
  COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
    -DROOT=${TUFT_INSTALL_TEST_ROOT} -DPREFIX=${prefix} -P ${here}/install-prefix.cmake)
set_tests_properties(install.prefix PROPERTIES FIXTURES_SETUP tuft_prefix LABELS install
  TIMEOUT 120)
add_test(NAME install.cleanup
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${TUFT_INSTALL_TEST_ROOT})
set_tests_properties(install.cleanup PROPERTIES FIXTURES_CLEANUP tuft_prefix LABELS install)

add_test(NAME install.programs
  COMMAND ${here}/run-installed.sh ${prefix} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
    ${TUFT_XVFB_STATE})
set_tests_properties(install.programs PROPERTIES FIXTURES_REQUIRED tuft_prefix LABELS install
  TIMEOUT 300)
tuft_require_display(install.programs)

foreach(example core-sweep vtk-export)
  add_test(NAME install.example.${example}
    COMMAND ${CMAKE_COMMAND} -DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/${example}
      -DROOT=${TUFT_INSTALL_TEST_ROOT} -DPREFIX=${prefix} -DNAME=${example}
      -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER} -P ${here}/run-example.cmake)
  set_tests_properties(install.example.${example} PROPERTIES FIXTURES_REQUIRED tuft_prefix
    LABELS install TIMEOUT 300)
endforeach()

add_test(NAME install.desktop
  COMMAND ${here}/check-desktop.sh ${prefix})
set_tests_properties(install.desktop PROPERTIES FIXTURES_REQUIRED tuft_prefix LABELS install
  TIMEOUT 120)

add_test(NAME install.man
  COMMAND ${CMAKE_COMMAND} -DTUFT=$<TARGET_FILE:tuft> -DMODELER=$<TARGET_FILE:tuft-modeler>
    -DMAN_DIR=${CMAKE_BINARY_DIR}/share/man/man1 -P ${here}/check-man.cmake)
set_tests_properties(install.man PROPERTIES LABELS install TIMEOUT 60)

add_test(NAME install.icon
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:tuft-make-icon>
    -DOUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary/io.github.tuft.modeler.svg
    -DCOMMITTED=${PROJECT_SOURCE_DIR}/packaging/icons/io.github.tuft.modeler.svg
    -P ${here}/check-icon.cmake)
set_tests_properties(install.icon PROPERTIES LABELS install TIMEOUT 60)

add_test(NAME install.deb
  COMMAND ${here}/check-deb.sh ${CMAKE_BINARY_DIR} ${TUFT_INSTALL_TEST_ROOT}-deb
    ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
set_tests_properties(install.deb PROPERTIES LABELS install TIMEOUT 600)
