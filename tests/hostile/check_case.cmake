# Checks that a hostile case changed nothing (tests/hostile/CMakeLists.txt): the case folder
# holds exactly its inputs, each byte for byte as its source, and the symbolic links, plus
# only the ALLOWED outputs of a case the program accepts. A temporary file left behind, a
# rewritten input or a stray output all fail.
#   DIR       the case folder
#   FILES     "name=source" pairs joined by "|" (as for prepare_case.cmake)
#   SYMLINKS  "name=target" pairs joined by "|"
#   ALLOWED   names joined by "|" that may exist besides the inputs (outputs of an accepted case)
string(REPLACE "|" ";" files "${FILES}")
string(REPLACE "|" ";" symlinks "${SYMLINKS}")
string(REPLACE "|" ";" allowed "${ALLOWED}")

set(expected "")
set(failures "")
foreach(pair IN LISTS files)
  string(REGEX REPLACE "=.*" "" name "${pair}")
  string(REGEX REPLACE "^[^=]*=" "" source "${pair}")
  list(APPEND expected "${name}")
  if(NOT EXISTS "${DIR}/${name}")
    string(APPEND failures "\n  input ${name} is gone")
    continue()
  endif()
  file(SHA256 "${source}" want)
  file(SHA256 "${DIR}/${name}" got)
  if(NOT want STREQUAL got)
    string(APPEND failures "\n  input ${name} was changed")
  endif()
endforeach()
foreach(pair IN LISTS symlinks)
  string(REGEX REPLACE "=.*" "" name "${pair}")
  list(APPEND expected "${name}")
  if(NOT IS_SYMLINK "${DIR}/${name}")
    string(APPEND failures "\n  the link ${name} is gone")
  endif()
endforeach()

# Every entry of the folder, hidden ones and folders included.
file(GLOB_RECURSE entries LIST_DIRECTORIES false RELATIVE "${DIR}" "${DIR}/*")
foreach(entry IN LISTS entries)
  list(FIND expected "${entry}" known)
  list(FIND allowed "${entry}" output)
  if(known EQUAL -1 AND output EQUAL -1)
    string(APPEND failures "\n  ${entry} appeared in the case folder")
  endif()
endforeach()

if(failures)
  message(FATAL_ERROR "${DIR}:${failures}")
endif()
message(STATUS "${DIR}: unchanged (${entries})")
