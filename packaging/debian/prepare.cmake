# Run by CPack (CPACK_PRE_BUILD_SCRIPTS) on the staged /usr tree before it makes the .deb: what
# Debian policy asks of a binary package and `cmake --install` has no reason to do.
#   /usr/share/doc/tuft/copyright      the licence in Debian's machine-readable format
#   /usr/share/doc/tuft/changelog.gz   the package's changelog, gzip -9n
#   man pages                          gzip -9n
#   static libraries                   without their debug information, as dh_strip does
#   programs                           without the .comment section (the compiler's name)
#   LICENSE                            removed: copyright holds it (lintian extra-license-file)
cmake_minimum_required(VERSION 3.21)
file(GLOB_RECURSE staged_docs "${CPACK_TEMPORARY_DIRECTORY}/*/${CPACK_TUFT_DOCDIR}/README.md")
if(NOT staged_docs)
  message(FATAL_ERROR "prepare.cmake: no ${CPACK_TUFT_DOCDIR}/README.md under ${CPACK_TEMPORARY_DIRECTORY}")
endif()
list(GET staged_docs 0 readme)
get_filename_component(docdir "${readme}" DIRECTORY)
get_filename_component(usr "${docdir}/../../.." ABSOLUTE)

file(READ "${CPACK_TUFT_SOURCE_DIR}/LICENSE" licence)
string(REGEX REPLACE "\n\n" "\n.\n" licence "${licence}")
string(REGEX REPLACE "\n([^\n])" "\n \\1" licence "${licence}")
string(REGEX REPLACE "^MIT License\n \\.\n " "" licence "${licence}")
file(WRITE "${docdir}/copyright"
"Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/
Upstream-Name: tuft
Source: ${CPACK_DEBIAN_PACKAGE_HOMEPAGE}

Files: *
Copyright: 2026 The tuft authors
License: Expat

License: Expat
 ${licence}")

file(WRITE "${docdir}/changelog" "tuft (${CPACK_PACKAGE_VERSION}) unstable; urgency=medium

  * Built from the tuft sources with CMake and CPack (docs/install.md).

 -- ${CPACK_PACKAGE_CONTACT}  Thu, 17 Dec 2026 00:00:00 +0000
")

file(GLOB_RECURSE man_pages "${usr}/${CPACK_TUFT_MANDIR}/*.[1-9]")
foreach(file "${docdir}/changelog" ${man_pages})
  execute_process(COMMAND gzip -9nf "${file}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "prepare.cmake: gzip ${file} failed")
  endif()
endforeach()

file(GLOB_RECURSE archives "${usr}/lib/*.a")
foreach(archive ${archives})
  execute_process(COMMAND strip --strip-debug --remove-section=.comment --remove-section=.note
    --enable-deterministic-archives "${archive}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "prepare.cmake: strip ${archive} failed")
  endif()
endforeach()

file(GLOB programs "${usr}/bin/*")
foreach(program ${programs})
  execute_process(COMMAND strip --remove-section=.comment "${program}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "prepare.cmake: strip ${program} failed")
  endif()
endforeach()
file(REMOVE "${docdir}/LICENSE")
