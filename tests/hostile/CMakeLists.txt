# The catalogue of hostile inputs (docs/reliability.md, "Hostile inputs"): project files and
# head meshes that are broken, absurd or malicious, each run through the real `tuft` program.
# Every case gets three ctest entries:
#   hostile.<case>.<command>.prepare    copies the inputs into a fresh folder of their own
#   hostile.<case>.<command>            tuft_add_cli_test: exit status 2, the one-line message,
#                                       no output file and no temporary file left
#   hostile.<case>.<command>.unchanged  the folder holds exactly the inputs, byte for byte
# Inputs: projects/*.tuft.json and projects/heads/* (made by make_heads.py), the head cases'
# projects from head-case.tuft.json.in, and the large inputs written below at configure time.

set(sources ${CMAKE_CURRENT_SOURCE_DIR}/projects)
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${work} ${generated})

# tuft_hostile_case(<case> PROJECT <file> [FILES <name>=<source>...] [SYMLINKS <name>=<target>...]
#                   [COMMANDS <command>...] [EXPECT_EXIT <status>] STDERR <regex>)
# Runs `tuft <command>` (export, bake or info; default export and bake) on a copy of PROJECT,
# named <case>.tuft.json in the case folder, with FILES beside it (default: the sound sphere
# as heads/sphere.obj). With EXPECT_EXIT 0 the case is one the program accepts: the output
# must be written, and is the one file allowed to appear.
function(tuft_hostile_case case)
  cmake_parse_arguments(ARG "" "PROJECT;EXPECT_EXIT;STDERR" "FILES;SYMLINKS;COMMANDS" ${ARGN})
  if(NOT DEFINED ARG_EXPECT_EXIT)
    set(ARG_EXPECT_EXIT 2)
  endif()
  if(NOT ARG_COMMANDS)
    set(ARG_COMMANDS export bake)
  endif()
  if(NOT ARG_FILES)
    set(ARG_FILES heads/sphere.obj=${sources}/heads/sphere.obj)
  endif()
  set(files ${case}.tuft.json=${ARG_PROJECT} ${ARG_FILES})
  string(REPLACE ";" "|" files "${files}")
  string(REPLACE ";" "|" symlinks "${ARG_SYMLINKS}")

  foreach(command IN LISTS ARG_COMMANDS)
    set(name hostile.${case}.${command})
    set(dir ${work}/${case}.${command})
    set(project ${dir}/${case}.tuft.json)
    if(command STREQUAL "export")
      set(output out.vtp)
    elseif(command STREQUAL "bake")
      set(output out.tuft.json)
    else()
      set(output "")
    endif()
    set(args ${command} ${project})
    set(checks "")
    if(output)
      list(APPEND args -o ${dir}/${output})
      if(ARG_EXPECT_EXIT EQUAL 0)
        set(checks EXPECT_FILE ${dir}/${output})
      else()
        set(checks NO_FILE ${dir}/${output})
      endif()
    endif()

    add_test(NAME ${name}.prepare COMMAND ${CMAKE_COMMAND}
      "-DDIR=${dir}" "-DFILES=${files}" "-DSYMLINKS=${symlinks}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/prepare_case.cmake)
    tuft_add_cli_test(NAME ${name} ARGS ${args} EXPECT_EXIT ${ARG_EXPECT_EXIT}
      EXPECT_STDERR "${ARG_STDERR}" ${checks} LABELS hostile)
    set(allowed "")
    if(ARG_EXPECT_EXIT EQUAL 0)
      set(allowed ${output})
    endif()
    add_test(NAME ${name}.unchanged COMMAND ${CMAKE_COMMAND}
      "-DDIR=${dir}" "-DFILES=${files}" "-DSYMLINKS=${symlinks}" "-DALLOWED=${allowed}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_case.cmake)
    set_tests_properties(${name}.prepare PROPERTIES FIXTURES_SETUP ${name} LABELS hostile)
    set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED ${name})
    set_tests_properties(${name}.unchanged PROPERTIES FIXTURES_REQUIRED ${name} DEPENDS ${name}
      LABELS hostile)
  endforeach()
endfunction()

# The file named in a message: "tuft: <path of the case's project>: <where>: <reason>".
# In the regexes below "." stands for each ";" and each unmatched "]" of a message: CMake's
# argument lists split at the one and lose count of list elements at the other.
function(project_message out case text)
  string(REPLACE "." "\\." escaped "${case}")
  set(${out} "^tuft: [^\n]*/${escaped}\\.tuft\\.json: ${text}\n$" PARENT_SCOPE)
endfunction()

# --- Broken files ------------------------------------------------------------------------------
project_message(m empty "top level: the file is empty")
tuft_hostile_case(empty PROJECT ${sources}/empty.tuft.json STDERR "${m}")
project_message(m truncated "line 28, column 55: syntax error while parsing array - unexpected end of input. expected '.'")
tuft_hostile_case(truncated PROJECT ${sources}/truncated.tuft.json STDERR "${m}")
project_message(m garbage "line 1, column 1: syntax error while parsing value - invalid literal. last read: '[^\n]*'")
tuft_hostile_case(garbage PROJECT ${sources}/garbage.tuft.json STDERR "${m}")
project_message(m not-an-object "top level: expected an object, got an array")
tuft_hostile_case(not-an-object PROJECT ${sources}/not-an-object.tuft.json STDERR "${m}")
project_message(m wrong-format "format: expected \"tuft-project\", got \"blender-scene\"")
tuft_hostile_case(wrong-format PROJECT ${sources}/wrong-format.tuft.json STDERR "${m}")
project_message(m future-version "version: unknown format version 2 \\(this program reads 1\\)")
tuft_hostile_case(future-version PROJECT ${sources}/future-version.tuft.json STDERR "${m}")
project_message(m misspelt-key "tufts\\[0\\]\\.pionts: unknown key \\(did you mean \"points\"\\?\\)")
tuft_hostile_case(misspelt-key PROJECT ${sources}/misspelt-key.tuft.json STDERR "${m}")
project_message(m duplicate-key "tufts\\[1\\]\\.d: duplicate key")
tuft_hostile_case(duplicate-key PROJECT ${sources}/duplicate-key.tuft.json STDERR "${m}")

# --- Absurd numbers ----------------------------------------------------------------------------
project_message(m coordinate-1e308 "tufts\\[1\\]\\.points\\[1\\]\\[0\\]: 1e308 is outside -1e9\\.\\.1e9")
tuft_hostile_case(coordinate-1e308 PROJECT ${sources}/coordinate-1e308.tuft.json STDERR "${m}")
project_message(m coordinate-overflow "tufts\\[1\\]\\.points\\[1\\]\\[1\\]: expected a finite number")
tuft_hostile_case(coordinate-overflow PROJECT ${sources}/coordinate-overflow.tuft.json
  STDERR "${m}")
# JSON has no NaN: the bare word is a syntax error, the string is not a number.
project_message(m coordinate-nan-literal "line 8, column 71: syntax error while parsing value - invalid literal. last read: '8\\.9518, N'")
tuft_hostile_case(coordinate-nan-literal PROJECT ${sources}/coordinate-nan-literal.tuft.json
  STDERR "${m}")
project_message(m coordinate-nan-string "tufts\\[1\\]\\.points\\[1\\]\\[2\\]: expected a finite number")
tuft_hostile_case(coordinate-nan-string PROJECT ${sources}/coordinate-nan-string.tuft.json
  STDERR "${m}")
project_message(m d-zero "tufts\\[1\\]\\.d: 0 is outside 1\\.\\.100")
tuft_hostile_case(d-zero PROJECT ${sources}/d-zero.tuft.json STDERR "${m}")
project_message(m d-billion "tufts\\[1\\]\\.d: 1000000000 is outside 1\\.\\.100")
tuft_hostile_case(d-billion PROJECT ${sources}/d-billion.tuft.json STDERR "${m}")

# --- Ids ---------------------------------------------------------------------------------------
project_message(m duplicate-tuft-id "tufts\\[1\\]\\.id: duplicate id 1 \\(also tufts\\[0\\]\\)")
tuft_hostile_case(duplicate-tuft-id PROJECT ${sources}/duplicate-tuft-id.tuft.json STDERR "${m}")
project_message(m duplicate-fill-id "fills\\[1\\]\\.id: duplicate id 1 \\(also fills\\[0\\]\\)")
tuft_hostile_case(duplicate-fill-id PROJECT ${sources}/duplicate-fill-id.tuft.json STDERR "${m}")
project_message(m dangling-fill-start "fills\\[0\\]\\.start: no tuft with id 99")
tuft_hostile_case(dangling-fill-start PROJECT ${sources}/dangling-fill-start.tuft.json
  STDERR "${m}")
project_message(m dangling-fill-end "fills\\[0\\]\\.end: no tuft with id 3")
tuft_hostile_case(dangling-fill-end PROJECT ${sources}/dangling-fill-end.tuft.json STDERR "${m}")

# --- Head paths --------------------------------------------------------------------------------
project_message(m head-outside "head\\.path: '\\.\\./sphere\\.obj' leaves the project folder \\('\\.\\.' is not allowed\\)")
tuft_hostile_case(head-outside PROJECT ${sources}/head-outside.tuft.json STDERR "${m}")
project_message(m head-absolute "head\\.path: '/etc/passwd' is absolute \\(give it relative to the project folder\\)")
tuft_hostile_case(head-absolute PROJECT ${sources}/head-absolute.tuft.json STDERR "${m}")
project_message(m head-symlink-outside "head\\.path: 'heads/outside\\.obj' points outside the project folder")
tuft_hostile_case(head-symlink-outside PROJECT ${sources}/head-symlink-outside.tuft.json
  SYMLINKS heads/outside.obj=${sources}/heads/sphere.obj STDERR "${m}")
project_message(m head-directory "head\\.path: 'heads' is a directory")
tuft_hostile_case(head-directory PROJECT ${sources}/head-directory.tuft.json STDERR "${m}")
project_message(m head-missing "head\\.path: no such file 'heads/no-such-head\\.obj'")
tuft_hostile_case(head-missing PROJECT ${sources}/head-missing.tuft.json STDERR "${m}")
project_message(m head-nul "head\\.path: contains a NUL character")
tuft_hostile_case(head-nul PROJECT ${sources}/head-nul.tuft.json STDERR "${m}")

# --- Large inputs, written here rather than kept in the repository ------------------------------
# Each is written at configure time (25 MB in all, well under a second).
function(tuft_hostile_write name)
  file(WRITE ${generated}/${name} ${ARGN})
endfunction()
set(sphere_head "\"head\": {\"path\": \"heads/sphere.obj\"}")
# 100 000 levels of arrays: a recursive reader would overflow its stack.
string(REPEAT "[" 100000 open)
string(REPEAT "]" 100000 close)
tuft_hostile_write(deep-nesting.tuft.json
  "{\"format\": \"tuft-project\", \"version\": 1, \"name\": ${open}${close}}\n")
project_message(m deep-nesting "line 1, column 113: arrays and objects nest deeper than 64 levels")
tuft_hostile_case(deep-nesting PROJECT ${generated}/deep-nesting.tuft.json STDERR "${m}")
# An array of two million numbers where the tufts go (4 MB).
string(REPEAT "0," 1999999 zeros)
tuft_hostile_write(huge-array.tuft.json
  "{\"format\": \"tuft-project\", \"version\": 1, \"tufts\": [${zeros}0]}\n")
project_message(m huge-array "tufts: 2000000 tufts, at most 100000 are allowed")
tuft_hostile_case(huge-array PROJECT ${generated}/huge-array.tuft.json STDERR "${m}")
# One tuft of a million control points (kMaxControlPoints is 1000; 16 MB).
string(REPEAT "[0.5, 0.5, 11], " 999999 points)
tuft_hostile_write(million-points.tuft.json
  "{\"format\": \"tuft-project\", \"version\": 1, ${sphere_head},\n"
  " \"tufts\": [{\"id\": 1, \"points\": [${points}[0.5, 0.5, 12]]}]}\n")
project_message(m million-points "tufts\\[0\\]\\.points: 1000000 control points, at most 1000 are allowed")
tuft_hostile_case(million-points PROJECT ${generated}/million-points.tuft.json STDERR "${m}")
# One tuft more than kMaxTufts (5 MB).
string(REPEAT "{\"id\": 1, \"points\": [[0, 0, 11], [0, 0, 12]]},\n" 100000 tufts)
tuft_hostile_write(too-many-tufts.tuft.json
  "{\"format\": \"tuft-project\", \"version\": 1, ${sphere_head},\n"
  " \"tufts\": [${tufts}{\"id\": 1, \"points\": [[0, 0, 11], [0, 0, 12]]}]}\n")
project_message(m too-many-tufts "tufts: 100001 tufts, at most 100000 are allowed")
tuft_hostile_case(too-many-tufts PROJECT ${generated}/too-many-tufts.tuft.json STDERR "${m}")
# Exactly kMaxControlPoints points along a zigzag climbing out of the sphere: the limit itself
# is accepted and swept.
set(zigzag "")
foreach(i RANGE 999)
  math(EXPR x "1100 + (${i} % 7) * 10")
  math(EXPR y "(${i} % 5) * 10")
  math(EXPR z "${i} * 3")
  string(APPEND zigzag "[${x}e-2, ${y}e-2, ${z}e-2]")
  if(i LESS 999)
    string(APPEND zigzag ", ")
  endif()
endforeach()
tuft_hostile_write(points-at-limit.tuft.json
  "{\"format\": \"tuft-project\", \"version\": 1, ${sphere_head},\n"
  " \"tufts\": [{\"id\": 1, \"points\": [${zigzag}]}]}\n")
tuft_hostile_case(points-at-limit PROJECT ${generated}/points-at-limit.tuft.json EXPECT_EXIT 0
  COMMANDS export STDERR "^$")
unset(open)
unset(close)
unset(zeros)
unset(points)
unset(tufts)

# --- Limits of what a project may make -------------------------------------------------------------
# kMaxTuftsPerFill: k = 1e6 asks for 62 million tufts around the head.
# (The message names the fill but not the file: see docs/reliability.md, "Limits".)
tuft_hostile_case(fill-too-many-tufts PROJECT ${sources}/fill-too-many-tufts.tuft.json
  STDERR "^tuft: [^\n]*fills\\[0\\]: the fill would make 62832240 tufts around the head alone, more than the limit of 20000 per fill. lower mW\n$")

# Cases that ask for more memory than there is run under a 4 GiB address-space cap (prlimit),
# so that a build that does not refuse them fails with "out of memory" instead of taking the
# machine's memory. The cap cannot be used under AddressSanitizer, whose shadow memory alone is
# larger: there these cases are left out.
if(NOT TUFT_SANITIZE)
  find_program(TUFT_PRLIMIT prlimit)
endif()
# tuft_hostile_capped(<case> PROJECT <file> FILES <name>=<source>... STDERR <regex>)
# tuft_hostile_case for `tuft export` under the cap: tuft_add_cli_test's own script, since the
# function has no room for a prefix.
function(tuft_hostile_capped case)
  cmake_parse_arguments(ARG "" "PROJECT;STDERR" "FILES" ${ARGN})
  if(NOT TUFT_PRLIMIT)
    return()
  endif()
  set(name hostile.${case}.export)
  set(dir ${work}/${case}.export)
  set(files ${case}.tuft.json=${ARG_PROJECT} ${ARG_FILES})
  string(REPLACE ";" "|" files "${files}")
  add_test(NAME ${name}.prepare COMMAND ${CMAKE_COMMAND}
    "-DDIR=${dir}" "-DFILES=${files}" -P ${CMAKE_CURRENT_SOURCE_DIR}/prepare_case.cmake)
  add_test(NAME ${name}
    COMMAND ${TUFT_PRLIMIT} --as=4294967296 ${CMAKE_COMMAND}
      "-DTUFT=$<TARGET_FILE:tuft>"
      "-DARGS=export|${dir}/${case}.tuft.json|-o|${dir}/out.vtp"
      "-DEXPECT_EXIT=2" "-DEXPECT_STDERR=${ARG_STDERR}" "-DNO_FILE=${dir}/out.vtp"
      -P ${TUFT_TEST_SOURCE_DIR}/cli/run_cli_test.cmake)
  add_test(NAME ${name}.unchanged COMMAND ${CMAKE_COMMAND}
    "-DDIR=${dir}" "-DFILES=${files}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_case.cmake)
  set_tests_properties(${name}.prepare PROPERTIES FIXTURES_SETUP ${name} LABELS hostile)
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED ${name} LABELS "cli;hostile"
    TIMEOUT 300)
  set_tests_properties(${name}.unchanged PROPERTIES FIXTURES_REQUIRED ${name} DEPENDS ${name}
    LABELS hostile)
endfunction()

# Triangles per export: sampling settings at their extremes (64 sides, 64 samples per segment,
# 12 refinements, tolerances of 1e-9) make two short tufts ask for about 256 million triangles
# (10 GB). This must be refused before anything that large is allocated.
tuft_hostile_capped(sweep-too-many-triangles PROJECT ${sources}/sweep-too-many-triangles.tuft.json
  FILES heads/sphere.obj=${sources}/heads/sphere.obj
  STDERR "^tuft: [^\n]*sweep-too-many-triangles\\.tuft\\.json: [^\n]*triangles, at most [0-9]+ are allowed\n$")

# --- Hostile heads -----------------------------------------------------------------------------
# Each is the project head-case.tuft.json.in (two tufts and a fill, so the generator casts rays
# at the head) with heads/<file>.
function(tuft_hostile_head file)
  cmake_parse_arguments(ARG "" "EXPECT_EXIT;STDERR" "" ${ARGN})
  string(REPLACE "." "-" case "head-${file}")
  set(HEAD ${file})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/head-case.tuft.json.in ${generated}/${case}.tuft.json
    @ONLY)
  set(exit 2)
  if(DEFINED ARG_EXPECT_EXIT)
    set(exit ${ARG_EXPECT_EXIT})
  endif()
  string(REPLACE "." "\\." escaped "${file}")
  set(stderr "${ARG_STDERR}")
  if(exit EQUAL 2)
    set(stderr "^tuft: [^\n]*/heads/${escaped}: ${ARG_STDERR}\n$")
  endif()
  tuft_hostile_case(${case} PROJECT ${generated}/${case}.tuft.json
    FILES heads/${file}=${sources}/heads/${file} EXPECT_EXIT ${exit} STDERR "${stderr}")
endfunction()

foreach(format obj ply stl vtp)
  tuft_hostile_head(empty.${format} STDERR "empty file")
endforeach()
tuft_hostile_head(garbage.obj STDERR "[^\n]+")
tuft_hostile_head(garbage.ply STDERR "not a PLY file \\(bad header\\)")
tuft_hostile_head(garbage.stl STDERR "not an STL file \\(neither ASCII \"solid\" nor a binary STL of the size its triangle count gives. truncated\\?\\)")
tuft_hostile_head(garbage.vtp STDERR "cannot be read as VTP: Error parsing XML in stream at line 1, column 2, byte index 2: not well-formed \\(invalid token\\)")
tuft_hostile_head(header-then-garbage.ply STDERR "PLY face 0 refers to vertex 1\\.21084e\\+09 of 162")
tuft_hostile_head(truncated.obj STDERR "cannot be read as OBJ: Error reading file near line 212 while processing the 'f' command")
tuft_hostile_head(truncated.ply STDERR "truncated PLY: the file ends inside face 125 of 320")
tuft_hostile_head(truncated.stl STDERR "not an STL file \\(neither ASCII \"solid\" nor a binary STL of the size its triangle count gives. truncated\\?\\)")
tuft_hostile_head(truncated.vtp STDERR "cannot be read as VTP: Error parsing XML in stream at line 12, column 980, byte index 5464: no element found")
foreach(format obj ply vtp)
  tuft_hostile_head(no-triangles.${format}
    STDERR "not a triangle mesh \\(the [A-Z]+ file has no polygons\\)")
endforeach()
# An 84-byte binary STL that says it holds no triangles.
tuft_hostile_head(no-triangles.stl STDERR "[^\n]*")
foreach(format obj ply stl vtp)
  tuft_hostile_head(nan-vertices.${format} STDERR "[^\n]*(not finite|not a finite number)")
endforeach()
tuft_hostile_head(huge-vertices.obj STDERR "[^\n]+")
# Degenerate faces are skipped by the ray queries and a non-manifold head still answers them:
# both are common in scanned and hand-edited meshes, and the hair on them is what it would be
# without the defect. A head made of nothing but degenerate faces has no surface at all.
tuft_hostile_head(degenerate.obj EXPECT_EXIT 0
  STDERR "^$")
tuft_hostile_head(non-manifold.obj EXPECT_EXIT 0 STDERR "^$")
tuft_hostile_head(only-degenerate.obj STDERR "[^\n]*degenerate")
# vtkPLYReader skips the header line of an element it does not know but not its data, and
# reads the vertices and faces from the wrong bytes: garbage, or a crash (fuzz_head_ply).
tuft_hostile_head(extra-element.ply STDERR "[^\n]*\"junk\"[^\n]*")
tuft_hostile_head(two-vertex-elements.ply STDERR "[^\n]*vertex[^\n]*")
# Heads that ask the readers for more memory than there is (memory/, not seeds of the fuzz
# targets), under the cap: a binary STL whose header starts with "solid" and whose count says
# 400 million triangles, which the reader would believe (fuzz_head_stl); a compressed .vtp
# whose compression header gives 2.8 billion blocks, which the reader would allocate
# (fuzz_head_vtp). Both are refused before the reader runs.
foreach(pair
    "solid-but-binary.stl|not an STL file \\(neither ASCII \"solid\" nor a binary STL of the size its triangle count gives. truncated\\?\\)"
    "huge-block-count.vtp|the compressed data array \"[A-Za-z]+\" claims [^\n]+")
  string(REPLACE "|" ";" pair "${pair}")
  list(GET pair 0 file)
  list(GET pair 1 message)
  string(REPLACE "." "-" case "head-${file}")
  string(REPLACE "." "\\." escaped "${file}")
  set(HEAD ${file})
  configure_file(head-case.tuft.json.in ${generated}/${case}.tuft.json @ONLY)
  tuft_hostile_capped(${case} PROJECT ${generated}/${case}.tuft.json
    FILES heads/${file}=${CMAKE_CURRENT_SOURCE_DIR}/memory/${file}
    STDERR "^tuft: [^\n]*/heads/${escaped}: ${message}\n$")
endforeach()

# === Readers bounded before they allocate (docs/reliability.md, "Readers") =======================
# Heads and baselines that crashed, hung, took memory without bound or were read wrongly before
# the readers' limits: each is refused at once with its message. Inputs: readers/ (small, made
# by make_readers.py) and, written here at configure time, the large .vtp heads (14 MB in all).
# The cases about hangs have a TIMEOUT of 30 s, the one about memory runs under the 4 GiB cap
# too (tuft_hostile_capped), so that a build without the limits fails quickly instead of taking
# the machine; with them each takes well under a second.
set(readers ${CMAKE_CURRENT_SOURCE_DIR}/readers)

# tuft_hostile_reader_head(<file> SOURCE <path> STDERR <reason regex> [EXPECT_EXIT 0] [CAPPED])
# The head case of `file` (the project head-case.tuft.json.in with heads/<file>), as export
# and bake, each with a TIMEOUT of 30 s; CAPPED: export only, under the address-space cap.
function(tuft_hostile_reader_head file)
  cmake_parse_arguments(ARG "CAPPED" "SOURCE;STDERR;EXPECT_EXIT" "" ${ARGN})
  string(REPLACE "." "-" case "head-${file}")
  set(HEAD ${file})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/head-case.tuft.json.in ${generated}/${case}.tuft.json
    @ONLY)
  string(REPLACE "." "\\." escaped "${file}")
  set(stderr "^tuft: [^\n]*/heads/${escaped}: ${ARG_STDERR}\n$")
  if(ARG_CAPPED)
    tuft_hostile_capped(${case} PROJECT ${generated}/${case}.tuft.json
      FILES heads/${file}=${ARG_SOURCE} STDERR "${stderr}")
    if(TEST hostile.${case}.export)
      set_tests_properties(hostile.${case}.export PROPERTIES TIMEOUT 30)
    endif()
    return()
  endif()
  set(exit 2)
  if(DEFINED ARG_EXPECT_EXIT)
    set(exit ${ARG_EXPECT_EXIT})
    set(stderr "${ARG_STDERR}")
  endif()
  tuft_hostile_case(${case} PROJECT ${generated}/${case}.tuft.json
    FILES heads/${file}=${ARG_SOURCE} EXPECT_EXIT ${exit} STDERR "${stderr}")
  set_tests_properties(hostile.${case}.export hostile.${case}.bake PROPERTIES TIMEOUT 30)
endfunction()

# .vtp heads whose XML VTK's parser cannot take: 200 000 nested elements overflowed its stack
# (SIGSEGV in ~vtkXMLDataElement, recursive); a 12 MB attribute and 150 000 attributes hung it
# (it gives expat the file in small pieces, and a long start tag is scanned again with each;
# each attribute is looked up among the element's earlier ones). The sphere of the CLI tests
# with the structure put into its <PolyData>.
file(READ ${sources}/heads/sphere.vtp sphere_vtp)
string(REPEAT "<a>" 200000 open)
string(REPEAT "</a>" 200000 close)
string(REPLACE "<PolyData>" "<PolyData>${open}${close}" text "${sphere_vtp}")
tuft_hostile_write(nesting-200000.vtp "${text}")
string(REPEAT "x" 12000000 long)
string(REPLACE "<PolyData>" "<PolyData junk=\"${long}\">" text "${sphere_vtp}")
tuft_hostile_write(attribute-12mb.vtp "${text}")
# 150 blocks of 1000 attributes, each name once (a<block>_<n>), in 1150 steps.
set(block "")
foreach(n RANGE 999)
  string(APPEND block " @${n}=\"\"")
endforeach()
set(many "")
foreach(b RANGE 149)
  string(REPLACE "@" "a${b}_" named "${block}")
  string(APPEND many "${named}")
endforeach()
unset(block)
unset(named)
string(REPLACE "<PolyData>" "<PolyData${many}>" text "${sphere_vtp}")
tuft_hostile_write(attributes-150000.vtp "${text}")
# A comment that never ends: scanned again with every piece too, up to the end of the file.
string(REPEAT "x" 12000000 long)
tuft_hostile_write(unclosed-comment.vtp "${sphere_vtp}<!--${long}")
unset(open)
unset(close)
unset(long)
unset(many)
unset(text)
tuft_hostile_reader_head(nesting-200000.vtp SOURCE ${generated}/nesting-200000.vtp
  STDERR "line 3: XML elements nest deeper than 32 levels")
tuft_hostile_reader_head(attribute-12mb.vtp SOURCE ${generated}/attribute-12mb.vtp
  STDERR "line 3: the attribute \"junk\" of <PolyData> is 12000000 bytes long, more than 4096")
tuft_hostile_reader_head(attributes-150000.vtp SOURCE ${generated}/attributes-150000.vtp
  STDERR "line 3: <PolyData> has 150000 attributes, more than 64")
tuft_hostile_reader_head(unclosed-comment.vtp SOURCE ${generated}/unclosed-comment.vtp
  STDERR "line [0-9]+: an XML tag, comment or declaration longer than 65536 bytes")
# Point data of 100 000 000 components for each of 162 points: 16 GB allocated and filled.
tuft_hostile_reader_head(components.vtp SOURCE ${readers}/components.vtp CAPPED
  STDERR "the data array \"junk\" has 100000000 components \\(NumberOfComponents\\), at most 1024 are allowed")
# A string array of point data whose values are not strings ended by 0: SIGSEGV in
# vtkXMLDataReader::ReadPieceData (found by fuzz_vtp_structure on its first seeds).
tuft_hostile_reader_head(string-point-data.vtp SOURCE ${readers}/string-point-data.vtp
  STDERR "the data array \"labels\" of <PointData> is a String array, which the VTP reader cannot read safely \\(a head needs none\\)")
# Cell data that cannot be read, in a Piece without point data: SIGSEGV in
# vtkXMLDataReader::ReadPieceData (its message names the missing <PointData>; found by
# fuzz_vtp_structure). A head's point and cell data are not read now: the head is accepted.
tuft_hostile_reader_head(cell-data-unreadable.vtp SOURCE ${readers}/cell-data-unreadable.vtp
  EXPECT_EXIT 0 STDERR "^$")
# PLY faces of more corners than a byte counts: vtkPLYReader kept the count modulo 256, so that
# 300 corners were read as 44 without a word (and 256 as none). 255 is read whole.
foreach(file face-256-corners.ply face-300-corners.ply face-300-corners-ascii.ply)
  string(REGEX MATCH "[0-9]+" corners "${file}")
  tuft_hostile_reader_head(${file} SOURCE ${readers}/${file}
    STDERR "PLY face 320 has ${corners} corners, more than the 255 the PLY reader can read \\(split it into smaller faces\\)")
endforeach()
tuft_hostile_reader_head(face-255-corners.ply SOURCE ${readers}/face-255-corners.ply EXPECT_EXIT 0
  STDERR "^$")

# Baselines of `tuft render --baseline` that libpng cannot read: vtkPNGReader went on after
# libpng's error and crashed (SIGSEGV), or, for a header of 100 000 x 100 000 pixels, tried to
# allocate 30 GB. The baseline is read before the rendering now, so these need no picture; the
# display is there so that a build that renders first fails by its crash, not by the display.
foreach(pair
    "truncated|the file ends early \\(truncated\\)"
    "bad-crc|IDAT: CRC error"
    "corrupt-data|IDAT: incorrect header check"
    "huge-header|larger than 8192 pixels a side, the most tuft renders")
  string(REPLACE "|" ";" pair "${pair}")
  list(GET pair 0 defect)
  list(GET pair 1 message)
  set(dir ${work}/baseline-${defect}.render)
  file(MAKE_DIRECTORY ${dir})
  tuft_add_cli_test(NAME hostile.baseline-${defect}.render DISPLAY
    ARGS render ${TUFT_TEST_SOURCE_DIR}/cli/projects/tiny.tuft.json -o ${dir}/out.png --size 64x64
      --baseline ${readers}/baseline-${defect}.png
    EXPECT_EXIT 1 EXPECT_STDERR "^tuft: cannot read [^\n]*/baseline-${defect}\\.png: ${message}\n$"
    NO_FILE ${dir}/out.png LABELS hostile)
  set_tests_properties(hostile.baseline-${defect}.render PROPERTIES TIMEOUT 30)
endforeach()

# --- Outputs and messages (docs/reliability.md, "Outputs") ---------------------------------------
# tuft_hostile_output(<case> ARGS <arg>... [SYMLINKS|HARDLINKS|COPIES <name>=<x>...]
#                     [FIFOS|FOLDERS <name>...] [ALLOWED <regex>...] EXPECT_EXIT <status>
#                     [STDOUT <regex>] STDERR <regex>)
# One ctest entry, hostile.output.<case> (output_case.cmake): tiny.tuft.json and its head
# sphere-head.obj in a fresh folder (@DIR@ in ARGS), the command run once, then the folder must
# be as it was. An output that is an input of the command, a FIFO, a device or a folder is
# refused (status 2) before anything is written; messages are one line of printable text.
function(tuft_hostile_output case)
  cmake_parse_arguments(ARG "" "EXPECT_EXIT;STDOUT;STDERR"
    "ARGS;SYMLINKS;HARDLINKS;COPIES;FIFOS;FOLDERS;ALLOWED" ${ARGN})
  if(NOT DEFINED ARG_STDOUT)
    set(ARG_STDOUT "^$")
  endif()
  foreach(list ARGS SYMLINKS HARDLINKS COPIES FIFOS FOLDERS ALLOWED)
    string(REPLACE ";" "|" ${list} "${ARG_${list}}")
  endforeach()
  add_test(NAME hostile.output.${case} COMMAND ${CMAKE_COMMAND}
    "-DTUFT=$<TARGET_FILE:tuft>" "-DDIR=${work}/output.${case}"
    "-DPROJECTS=${TUFT_TEST_SOURCE_DIR}/cli/projects" "-DARGS=${ARGS}" "-DSYMLINKS=${SYMLINKS}"
    "-DHARDLINKS=${HARDLINKS}" "-DCOPIES=${COPIES}" "-DFIFOS=${FIFOS}" "-DFOLDERS=${FOLDERS}"
    "-DALLOWED=${ALLOWED}" "-DEXPECT_EXIT=${ARG_EXPECT_EXIT}" "-DEXPECT_STDOUT=${ARG_STDOUT}"
    "-DEXPECT_STDERR=${ARG_STDERR}" -P ${CMAKE_CURRENT_SOURCE_DIR}/output_case.cmake)
  set_tests_properties(hostile.output.${case} PROPERTIES LABELS "cli;hostile" TIMEOUT 120)
endfunction()

set(project @DIR@/tiny.tuft.json)
set(reads "it is the project this command reads")
# The project itself, directly, through a symbolic link, a hard link and another spelling.
tuft_hostile_output(bake-over-project ARGS bake ${project} -o ${project}
  EXPECT_EXIT 2 STDERR "^tuft: cannot write [^\n]*/tiny\\.tuft\\.json: ${reads}\n$")
tuft_hostile_output(bake-over-link-to-project ARGS bake ${project} -o @DIR@/link.tuft.json
  SYMLINKS link.tuft.json=tiny.tuft.json
  EXPECT_EXIT 2 STDERR "^tuft: cannot write [^\n]*/link\\.tuft\\.json: ${reads} \\([^\n]*/tiny\\.tuft\\.json\\)\n$")
tuft_hostile_output(bake-over-hard-link-to-project ARGS bake ${project} -o @DIR@/hard.tuft.json
  HARDLINKS hard.tuft.json=tiny.tuft.json
  EXPECT_EXIT 2 STDERR "^tuft: cannot write [^\n]*/hard\\.tuft\\.json: ${reads} \\([^\n]*/tiny\\.tuft\\.json\\)\n$")
tuft_hostile_output(bake-over-project-spelt-otherwise ARGS bake ${project} -o @DIR@/./tiny.tuft.json
  EXPECT_EXIT 2 STDERR "^tuft: cannot write [^\n]*/\\./tiny\\.tuft\\.json: ${reads} \\([^\n]*\\)\n$")
# render writes a PNG wherever -o says, whatever its extension.
tuft_hostile_output(render-over-project ARGS render ${project} -o ${project}
  EXPECT_EXIT 2 STDERR "^tuft: cannot write [^\n]*/tiny\\.tuft\\.json: ${reads}\n$")
# The head, found only once the project is read.
tuft_hostile_output(export-over-head ARGS export ${project} -o @DIR@/sphere-head.obj
  EXPECT_EXIT 2 STDERR "^tuft: cannot write [^\n]*/sphere-head\\.obj: it is the head this command reads\n$")
tuft_hostile_output(export-over-link-to-head ARGS export ${project} -o @DIR@/h.obj
  SYMLINKS h.obj=sphere-head.obj
  EXPECT_EXIT 2 STDERR "^tuft: cannot write [^\n]*/h\\.obj: it is the head this command reads \\([^\n]*/sphere-head\\.obj\\)\n$")
tuft_hostile_output(bake-over-head ARGS bake ${project} -o @DIR@/sphere-head.obj
  EXPECT_EXIT 2 STDERR "^tuft: cannot write [^\n]*/sphere-head\\.obj: it is the head this command reads\n$")
# The baseline of a comparison: refused before the rendering (no X display needed).
tuft_hostile_output(render-over-baseline ARGS render ${project} -o @DIR@/b.png --baseline @DIR@/b.png
  COPIES b.png=${TUFT_TEST_SOURCE_DIR}/baselines/tiny-back.png
  EXPECT_EXIT 2 STDERR "^tuft: cannot write [^\n]*/b\\.png: it is the baseline this command reads\n$")
# Not regular files: a FIFO (the writer would block on it), a device, a link to a device, a
# folder.
tuft_hostile_output(export-to-fifo ARGS export ${project} -o @DIR@/out.vtp FIFOS out.vtp
  EXPECT_EXIT 2 STDERR "^tuft: cannot write [^\n]*/out\\.vtp: not a regular file\n$")
tuft_hostile_output(bake-to-fifo ARGS bake ${project} -o @DIR@/out.tuft.json FIFOS out.tuft.json
  EXPECT_EXIT 2 STDERR "^tuft: cannot write [^\n]*/out\\.tuft\\.json: not a regular file\n$")
tuft_hostile_output(bake-to-device ARGS bake ${project} -o /dev/null
  EXPECT_EXIT 2 STDERR "^tuft: cannot write /dev/null: not a regular file\n$")
tuft_hostile_output(export-to-link-to-device ARGS export ${project} -o @DIR@/out.stl
  SYMLINKS out.stl=/dev/null
  EXPECT_EXIT 2 STDERR "^tuft: cannot write [^\n]*/out\\.stl: not a regular file\n$")
tuft_hostile_output(export-to-folder ARGS export ${project} -o @DIR@/out.glb FOLDERS out.glb
  EXPECT_EXIT 2 STDERR "^tuft: cannot write [^\n]*/out\\.glb: Is a directory\n$")
# A 255-byte file name: the temporary beside it gets a shorter one.
tuft_hostile_output(export-255-byte-name ARGS export ${project} -o @DIR@/@LONG@.vtp
  ALLOWED "@LONG@\\.vtp" EXPECT_EXIT 0 STDOUT "^wrote [^\n]*n\\.vtp: 8 tufts, 3568 points, 7104 triangles\n$"
  STDERR "^$")
# Its .bin: the stem cut at 231 bytes, with the hash.
tuft_hostile_output(export-255-byte-gltf-name ARGS export ${project} -o @DIR@/@LONG250@.gltf
  ALLOWED "@LONG250@\\.gltf" "n+\\.[0-9a-f]+\\.bin" EXPECT_EXIT 0
  STDOUT "^wrote [^\n]*n\\.gltf and [^\n]*n\\.[0-9a-f]+\\.bin: 8 tufts[^\n]*\n$" STDERR "^$")
# Messages: escape sequences (ESC c resets a terminal) and line breaks in paths are shown
# escaped, on one line.
tuft_hostile_output(message-escapes-output-name
  ARGS export ${project} -o "@DIR@/x@ESC@c@NL@y.vtp"
  ALLOWED "x@ESC@c@NL@y\\.vtp" EXPECT_EXIT 0
  STDOUT "^wrote [^\n]*/x\\\\ec\\\\ny\\.vtp: 8 tufts[^\n]*\n$" STDERR "^$")
tuft_hostile_output(message-escapes-missing-project
  ARGS info "@DIR@/no@ESC@c@NL@such.tuft.json"
  EXPECT_EXIT 2 STDERR "^tuft: [^\n]*/no\\\\ec\\\\nsuch\\.tuft\\.json: no such file\n$")
# Option values: NaN and infinity are no threshold; a range names its bounds readably
# (CLI11's NonNegativeNumber printed DBL_MAX in 309 digits).
tuft_hostile_output(threshold-nan
  ARGS render ${project} -o @DIR@/t.png --baseline @DIR@/b.png --threshold nan
  EXPECT_EXIT 2 STDERR "^tuft: --threshold: nan is not a finite number of 0 or more \\(see tuft --help\\)\n$")
tuft_hostile_output(threshold-infinite
  ARGS render ${project} -o @DIR@/t.png --baseline @DIR@/b.png --threshold inf
  EXPECT_EXIT 2 STDERR "^tuft: --threshold: inf is not a finite number of 0 or more \\(see tuft --help\\)\n$")
tuft_hostile_output(threads-negative ARGS --threads -1 info ${project}
  EXPECT_EXIT 2 STDERR "^tuft: --threads: Value -1 not in range 0 to 1024 \\(see tuft --help\\)\n$")

# --- Memory without bound and valid inputs that failed (docs/reliability.md, "Limits") ----------
# tuft_hostile_bounded(<case> CAP <bytes> COMMAND <export|bake|info> PROJECT <file>
#                      [FILES <name>=<source>...] [EXPECT_EXIT <status>] STDERR <regex>)
# tuft_hostile_case under an address-space cap of CAP bytes (prlimit, as tuft_hostile_capped):
# each of these asked for gigabytes before the limit that refuses it was checked, and must now
# be refused (or done) within the cap. Left out where prlimit is (the sanitizer tree).
function(tuft_hostile_bounded case)
  cmake_parse_arguments(ARG "" "CAP;COMMAND;PROJECT;EXPECT_EXIT;STDERR" "FILES" ${ARGN})
  if(NOT TUFT_PRLIMIT)
    return()
  endif()
  if(NOT DEFINED ARG_EXPECT_EXIT)
    set(ARG_EXPECT_EXIT 2)
  endif()
  set(name hostile.${case}.${ARG_COMMAND})
  set(dir ${work}/${case}.${ARG_COMMAND})
  set(files ${case}.tuft.json=${ARG_PROJECT} ${ARG_FILES})
  string(REPLACE ";" "|" files "${files}")
  set(args "${ARG_COMMAND}|${dir}/${case}.tuft.json")
  set(check "")
  set(allowed "")
  if(ARG_COMMAND STREQUAL "export" OR ARG_COMMAND STREQUAL "bake")
    set(output out.vtp)
    if(ARG_COMMAND STREQUAL "bake")
      set(output out.tuft.json)
    endif()
    string(APPEND args "|-o|${dir}/${output}")
    if(ARG_EXPECT_EXIT EQUAL 0)
      set(check "-DEXPECT_FILE=${dir}/${output}")
      set(allowed ${output})
    else()
      set(check "-DNO_FILE=${dir}/${output}")
    endif()
  endif()
  add_test(NAME ${name}.prepare COMMAND ${CMAKE_COMMAND}
    "-DDIR=${dir}" "-DFILES=${files}" -P ${CMAKE_CURRENT_SOURCE_DIR}/prepare_case.cmake)
  add_test(NAME ${name}
    COMMAND ${TUFT_PRLIMIT} --as=${ARG_CAP} ${CMAKE_COMMAND}
      "-DTUFT=$<TARGET_FILE:tuft>" "-DARGS=${args}"
      "-DEXPECT_EXIT=${ARG_EXPECT_EXIT}" "-DEXPECT_STDERR=${ARG_STDERR}" ${check}
      -P ${TUFT_TEST_SOURCE_DIR}/cli/run_cli_test.cmake)
  add_test(NAME ${name}.unchanged COMMAND ${CMAKE_COMMAND}
    "-DDIR=${dir}" "-DFILES=${files}" "-DALLOWED=${allowed}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_case.cmake)
  set_tests_properties(${name}.prepare PROPERTIES FIXTURES_SETUP ${name} LABELS hostile)
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED ${name} LABELS "cli;hostile"
    TIMEOUT 300)
  set_tests_properties(${name}.unchanged PROPERTIES FIXTURES_REQUIRED ${name} DEPENDS ${name}
    LABELS hostile)
endfunction()

set(memory ${CMAKE_CURRENT_SOURCE_DIR}/memory)
set(scaled ${CMAKE_CURRENT_SOURCE_DIR}/scaled)
# 40 MB of nested empty arrays under an unknown key: the old document reader built all of it
# (31 times the file); the value of an unknown key is now only checked for syntax.
string(REPEAT "[[[[[[[[]]]]]]]]," 2350000 nested)
tuft_hostile_write(unknown-key-nested.tuft.json
  "{\"format\": \"tuft-project\", \"version\": 1, \"junk\": [${nested}[]]}\n")
unset(nested)
project_message(m unknown-key-nested "junk: unknown key \\(expected one of: format, version, name, head, settings, tufts, fills, references, groups\\)")
tuft_hostile_bounded(unknown-key-nested CAP 671088640 COMMAND info
  PROJECT ${generated}/unknown-key-nested.tuft.json STDERR "${m}")
# A 20 KB project: five fills once around a tuft of 1000 control points, each within the
# count of tufts per fill, together 62 000 tufts and 6 billion triangles. The strokes alone
# took 1.5 GB (and the sweep's samples gigabytes more) before the triangle limit was checked.
tuft_hostile_bounded(fill-triangles CAP 671088640 COMMAND export
  PROJECT ${memory}/fill-triangles.tuft.json FILES heads/sphere.obj=${sources}/heads/sphere.obj
  STDERR "^tuft: [^\n]*fill-triangles\\.tuft\\.json: fills\\[0\\]: the fill would make 6220 tufts of 1000 control points around the head alone, at least 596970720 triangles \\(settings\\.sides, settings\\.sampling\\), at most 50000000 are allowed. lower mW\n$")
# Five fills of 84-point tufts at 3 sides, within every count: baked, 47 000 tufts and 270 MiB
# of text, which the program then refused to load. Refused before the text is made.
tuft_hostile_bounded(bake-too-large CAP 1073741824 COMMAND bake
  PROJECT ${memory}/bake-too-large.tuft.json FILES heads/sphere.obj=${sources}/heads/sphere.obj
  STDERR "^tuft: [^\n]*/out\\.tuft\\.json: the project would be at least 266 MiB as a file, more than the 256 MiB of a project file \\(it could not be loaded again\\)\n$")
# One fill more than kMaxFills (3 MB): counted, not built.
string(REPEAT "{\"id\": 1, \"start\": 1, \"end\": 1}," 100000 fills)
tuft_hostile_write(too-many-fills.tuft.json
  "{\"format\": \"tuft-project\", \"version\": 1, ${sphere_head},\n"
  " \"tufts\": [{\"id\": 1, \"points\": [[0, 0, 11], [0, 0, 12]]}],\n"
  " \"fills\": [${fills}{\"id\": 1, \"start\": 1, \"end\": 1}]}\n")
unset(fills)
project_message(m too-many-fills "fills: 100001 fills, at most 100000 are allowed")
tuft_hostile_case(too-many-fills PROJECT ${generated}/too-many-fills.tuft.json COMMANDS info
  STDERR "${m}")
# The sphere of radius 10 and its project in other units (make_scaled.py): a perfect sphere of
# radius 1e6 or 1e-7 was "not a sphere: the upper vertices lie in a plane" (one tolerance for
# lengths squared and for numbers without a unit). Both are fitted and exported.
foreach(radius 1e6 1e-7)
  tuft_hostile_case(sphere-radius-${radius} PROJECT ${scaled}/sphere-${radius}.tuft.json
    FILES heads/sphere-${radius}.obj=${scaled}/sphere-${radius}.obj COMMANDS export
    EXPECT_EXIT 0 STDERR "^$")
endforeach()
# Values the reader accepted and the sweep could not do ("hair mesh: position 1 is not
# finite", naming neither the file nor the setting): now refused at load with their key, or
# swept. A stroke that turns straight back (S_3 = S_1; S_2 = H, with P_0 between them) has no
# Catmull-Rom direction there and is swept as a cusp.
set(values ${CMAKE_CURRENT_SOURCE_DIR}/values)
project_message(m diameter-scale-1e100 "settings\\.diameterScale: 1e100 is outside \\(0, 1e6.")
tuft_hostile_case(diameter-scale-1e100 PROJECT ${values}/diameter-scale-1e100.tuft.json
  COMMANDS export STDERR "${m}")
project_message(m f-1e-300 "settings\\.f: 1e-300 is outside 1e-6\\.\\.1e9")
tuft_hostile_case(f-1e-300 PROJECT ${values}/f-1e-300.tuft.json COMMANDS export STDERR "${m}")
foreach(case doubling-back second-point-at-h)
  tuft_hostile_case(${case} PROJECT ${values}/${case}.tuft.json COMMANDS export EXPECT_EXIT 0
    STDERR "^$")
endforeach()

# === Counts of a head file before its reader allocates (docs/reliability.md, "Readers") ==========
# The header's counts against what the bytes after the header hold (each instance its scalar
# sizes and list counts, the elements one after the other) and the limit of a head (20 million
# vertices or faces, as for .vtp), checked before the rest of the file is read; under the cap.
tuft_hostile_reader_head(faces-10000000.ply SOURCE ${readers}/faces-10000000.ply CAPPED
  STDERR "truncated PLY: 10000000 face elements cannot fit in 4160 bytes")
tuft_hostile_reader_head(faces-30000000.ply SOURCE ${readers}/faces-30000000.ply CAPPED
  STDERR "the PLY header declares 30000000 face elements, more than a head may have \\(20000000\\)")
# The double-precision OBJ and PLY readers (make_readers.py): a big-endian PLY of double
# coordinates is read and exported; cut inside its faces, with counts the file cannot
# hold, an infinite coordinate, a face index past the vertices, or an OBJ index counting back
# past the first vertex, each is refused with its reason.
tuft_hostile_reader_head(sphere-double-be.ply SOURCE ${readers}/sphere-double-be.ply
  EXPECT_EXIT 0 STDERR "^$")
tuft_hostile_reader_head(truncated-double-be.ply SOURCE ${readers}/truncated-double-be.ply
  STDERR "truncated PLY: the file ends inside face 300 of 320")
tuft_hostile_reader_head(counts-beyond-file-ascii.ply SOURCE ${readers}/counts-beyond-file-ascii.ply
  STDERR "truncated PLY: 5000000 vertex elements cannot fit in [0-9]+ bytes")
tuft_hostile_reader_head(inf-vertex.ply SOURCE ${readers}/inf-vertex.ply
  STDERR "vertex 5 is not finite")
tuft_hostile_reader_head(index-out-of-range.ply SOURCE ${readers}/index-out-of-range.ply
  STDERR "PLY face 7 refers to vertex 162 of 162")
tuft_hostile_reader_head(negative-index-before-start.obj
  SOURCE ${readers}/negative-index-before-start.obj
  STDERR "line 164: index \"-163\" refers to a missing vertex")
# Heads far from the origin, inside the coordinate range (make_offset.py): the sphere of radius
# 10 and its project moved to (1e5, 0, 0) as .obj and as .ply of double coordinates, and to
# (1e8, 1e8, 1e8) as .obj, .ply of double coordinates and .vtp of Float64 points, all read in
# double precision (VTK's OBJ and PLY readers read single precision, a step of 8 at 1e8: the
# sphere was refused there as planar). Each is fitted and exported.
set(offset ${CMAKE_CURRENT_SOURCE_DIR}/offset)
foreach(pair 1e5|obj 1e5|ply 1e8|obj 1e8|ply 1e8|vtp)
  string(REPLACE "|" ";" pair "${pair}")
  list(GET pair 0 at)
  list(GET pair 1 ext)
  tuft_hostile_case(sphere-at-${at}-${ext} PROJECT ${offset}/sphere-at-${at}-${ext}.tuft.json
    FILES heads/sphere-at-${at}.${ext}=${offset}/sphere-at-${at}.${ext} COMMANDS export
    EXPECT_EXIT 0 STDERR "^$")
endforeach()
# The three heads at 1e8 are one head: the hair exported on the .obj and on the .ply is the
# hair exported on the .vtp, byte for byte.
foreach(ext obj ply vtp)
  set_tests_properties(hostile.sphere-at-1e8-${ext}.export PROPERTIES
    FIXTURES_SETUP hostile-sphere-at-1e8-exports)
endforeach()
foreach(ext obj ply)
  add_test(NAME hostile.sphere-at-1e8-${ext}.same-as-vtp COMMAND ${CMAKE_COMMAND} -E compare_files
    ${work}/sphere-at-1e8-${ext}.export/out.vtp ${work}/sphere-at-1e8-vtp.export/out.vtp)
  set_tests_properties(hostile.sphere-at-1e8-${ext}.same-as-vtp PROPERTIES LABELS hostile
    FIXTURES_REQUIRED hostile-sphere-at-1e8-exports)
endforeach()

# === Compressed .vtp heads (docs/reliability.md, "Readers") ======================================
# The sphere in VTK's compressed layout with compression headers that claim more than the
# arrays need, more than the limits or more than zlib can give (make_compressed.py, run here:
# 3 MB in the build tree, in well under a second). vtkXMLDataParser allocates a block's claimed
# size before it decompresses into it, and the arrays their declared size before they are read:
# the zlib bomb (a valid stream of 1 GiB in 1 MB, of which the array needs 3888 bytes) was read
# with 1 GiB allocated and exit 0, and the others took up to 960 MB before failing. Under a cap
# of 640 MiB, so that a build without the limits fails by its memory; the two sound files, with
# UInt64 and UInt32 header words, appended and inline, are read.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(compressed ${generated}/compressed)
  execute_process(COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_compressed.py
    ${compressed} RESULT_VARIABLE made)
  if(NOT made EQUAL 0)
    message(FATAL_ERROR "make_compressed.py failed: ${made}")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/make_compressed.py)
  foreach(file compressed-sphere.vtp compressed-sphere-inline.vtp)
    tuft_hostile_reader_head(${file} SOURCE ${compressed}/${file} EXPECT_EXIT 0 STDERR "^$")
  endforeach()
  tuft_hostile_reader_head(ratio-block.vtp SOURCE ${compressed}/ratio-block.vtp
    STDERR "the compressed data array \"Points\" claims 3888 bytes from the 3 compressed bytes of block 0, more than zlib can give \\(1032 bytes from each\\)")
  foreach(pair
      "zlib-bomb.vtp|the compressed data array \"Points\" claims 1073741824 bytes uncompressed, more than the 3888 bytes of its 162 tuples of 3 components"
      "ratio-declared.vtp|the data array \"Points\" declares 20000000 tuples of 3 components, more than its data in the file can hold \\([0-9]+ bytes at most\\)"
      "array-over-1gib.vtp|the compressed data array \"connectivity\" claims 2147483648 bytes uncompressed, more than 1 GiB"
      "arrays-over-2gib.vtp|the compressed data array \"connectivity\" makes the compressed arrays claim more than 2 GiB uncompressed together")
    string(REPLACE "|" ";" pair "${pair}")
    list(GET pair 0 file)
    list(GET pair 1 message)
    string(REPLACE "." "-" case "head-${file}")
    string(REPLACE "." "\\." escaped "${file}")
    set(HEAD ${file})
    configure_file(head-case.tuft.json.in ${generated}/${case}.tuft.json @ONLY)
    tuft_hostile_bounded(${case} CAP 671088640 COMMAND export
      PROJECT ${generated}/${case}.tuft.json FILES heads/${file}=${compressed}/${file}
      STDERR "^tuft: [^\n]*/heads/${escaped}: ${message}\n$")
  endforeach()
else()
  message(STATUS "tests/hostile: no Python 3, the compressed .vtp heads are left out")
endif()

# === The count limit of an .obj head (docs/reliability.md, "Limits") ============================
# 20 000 001 lines of "v", 40 MB, written here: counted by the first pass over the file and
# refused before anything is stored or any number read, under the 640 MiB cap (the file is
# read a line at a time; f lines are counted and limited by the same loop); 20 000 000 are
# within the limit and go on to be read, and the first line is refused as a vertex without
# numbers.
foreach(pair "v|20000001|20000001 vertices \\(v lines\\), more than a head may have \\(20000000\\)"
    "v|20000000|line 1: \"v\" needs 3 numbers")
  string(REPLACE "|" ";" pair "${pair}")
  list(GET pair 0 keyword)
  list(GET pair 1 count)
  list(GET pair 2 message)
  set(file ${keyword}-lines-${count}.obj)
  string(REPEAT "${keyword}\n" ${count} text)
  tuft_hostile_write(${file} "${text}")
  unset(text)
  string(REPLACE "." "-" case "head-${file}")
  string(REPLACE "." "\\." escaped "${file}")
  set(HEAD ${file})
  configure_file(head-case.tuft.json.in ${generated}/${case}.tuft.json @ONLY)
  tuft_hostile_bounded(${case} CAP 671088640 COMMAND export
    PROJECT ${generated}/${case}.tuft.json FILES heads/${file}=${generated}/${file}
    STDERR "^tuft: [^\n]*/heads/${escaped}: ${message}\n$")
endforeach()

# === Peak memory of reading an .obj or .ply head (docs/reliability.md, "Limits") ================
# 1 000 000 vertices and 2 000 000 triangles (make_large_heads.py, run here: 62 MB in the build
# tree), every vertex at the origin: read whole, then refused as degenerate before anything else
# is built from the head, so that `tuft info` holds what the reader made at its peak. Our readers
# take about 24 bytes a triangle (the mesh itself: 76 MB resident in all, under 128 MiB of
# address space); VTK's readers with their checks took about 90 (214 MB for the .ply, 222 MB for
# the .obj, and more than 256 MiB of address space). Under a cap of 192 MiB.
if(Python3_Interpreter_FOUND)
  set(large ${generated}/large)
  execute_process(COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_large_heads.py
    ${large} RESULT_VARIABLE made)
  if(NOT made EQUAL 0)
    message(FATAL_ERROR "make_large_heads.py failed: ${made}")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/make_large_heads.py)
  foreach(ext ply obj)
    set(file degenerate-2000000.${ext})
    set(case head-degenerate-2000000-${ext})
    set(HEAD ${file})
    configure_file(head-case.tuft.json.in ${generated}/${case}.tuft.json @ONLY)
    tuft_hostile_bounded(${case} CAP 201326592 COMMAND info
      PROJECT ${generated}/${case}.tuft.json FILES heads/${file}=${large}/${file}
      STDERR "^tuft: [^\n]*/heads/degenerate-2000000\\.${ext}: no triangle with a non-zero area: all 2000000 are degenerate\n$")
  endforeach()
endif()
