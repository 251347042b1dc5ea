# Tests of the `tuft` command-line tool: every command on every sample and on the small
# projects in projects/, and every way it must fail: exit status, the one-line message, and
# no output file left behind.

set(projects ${CMAKE_CURRENT_SOURCE_DIR}/projects)
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${out})
set(tiny ${projects}/tiny.tuft.json)

# --- Every command on every sample -------------------------------------------------------
file(GLOB samples CONFIGURE_DEPENDS ${TUFT_TEST_DATA_DIR}/samples/*.tuft.json)
foreach(project ${samples} ${tiny})
  get_filename_component(name ${project} NAME)
  string(REGEX REPLACE "\\.tuft\\.json$" "" name "${name}")
  foreach(format vtp ply obj stl)
    tuft_add_cli_test(NAME cli.${name}.export.${format}
      ARGS export ${project} -o ${out}/${name}.${format}
      EXPECT_STDOUT "^wrote .*/${name}\\.${format}: [1-9][0-9]* tufts, [1-9][0-9]* points, [1-9][0-9]* triangles\n$"
      EXPECT_FILE ${out}/${name}.${format})
  endforeach()
  tuft_add_cli_test(NAME cli.${name}.info
    ARGS info ${project}
    EXPECT_STDOUT "total tufts: [1-9][0-9]*\npoints: +[1-9][0-9]*\ntriangles: +[1-9][0-9]*\nbounds: +x ")
  tuft_add_cli_test(NAME cli.${name}.info.json
    ARGS info ${project} --json
    EXPECT_STDOUT "^{\n.*\"totalTufts\": [1-9][0-9]*,\n  \"points\": [1-9][0-9]*,\n  \"triangles\": [1-9][0-9]*,\n  \"bounds\": {")
  if(NOT project STREQUAL tiny) # its head file lies beside it: baked below
    tuft_add_cli_test(NAME cli.${name}.bake
      ARGS bake ${project} -o ${out}/${name}.baked.tuft.json
      EXPECT_STDOUT "^wrote .*: [1-9][0-9]* tufts, [0-9]+ fills baked\n$"
      EXPECT_FILE ${out}/${name}.baked.tuft.json)
    tuft_add_cli_test(NAME cli.${name}.bake.reload
      ARGS info ${out}/${name}.baked.tuft.json
      EXPECT_STDOUT "fills: +0\ntotal tufts: +[1-9][0-9]*\n")
    set_tests_properties(cli.${name}.bake PROPERTIES FIXTURES_SETUP ${name}_baked)
    set_tests_properties(cli.${name}.bake.reload PROPERTIES FIXTURES_REQUIRED ${name}_baked)
  endif()
  tuft_add_cli_test(NAME cli.${name}.render DISPLAY
    ARGS render ${project} -o ${out}/${name}.png --size 160x120 --view front
    EXPECT_STDOUT "^wrote .*/${name}\\.png \\(160x120, front\\)\n$"
    EXPECT_FILE ${out}/${name}.png)
endforeach()

# --- Exact figures of the small project --------------------------------------------------
# Two tufts on a sphere and one fill between them: N = 2 around (eq. 3), no crown tuft (the
# mU = 30 step of 65.7 degrees from 35 degrees of elevation crosses the crown), 4 neck tufts.
# Every tuft is closed, so triangles = 2 points - 4 tufts.
tuft_add_cli_test(NAME cli.tiny.info.figures
  ARGS info ${tiny}
  EXPECT_STDOUT "project: +tiny \\(.*tiny\\.tuft\\.json\\)\nhead: +file sphere-head\\.obj\nuser tufts: +2\nfills: +1\n  fill 1 \"back\": N=2 crown=0 neck=4\ntotal tufts: +8\n")
tuft_add_cli_test(NAME cli.tiny.info.json.figures
  ARGS info ${tiny} --json
  EXPECT_STDOUT "\"name\": \"tiny\",.*\"userTufts\": 2,\n  \"fills\": \\[\n    {\n      \"id\": 1,\n      \"name\": \"back\",\n      \"around\": 2,\n      \"crown\": 0,\n      \"neck\": 4\n    }\n  \\],\n  \"totalTufts\": 8,")
# Groups (docs/project-format.md, "groups"): tiny with its two tufts in a hidden group and an
# empty group; `info` counts the groups and prints the same figures otherwise (hidden tufts
# are built as any other).
tuft_add_cli_test(NAME cli.grouped.info
  ARGS info ${projects}/grouped.tuft.json
  EXPECT_STDOUT "project: +grouped \\(.*grouped\\.tuft\\.json\\)\nhead: +file sphere-head\\.obj\nuser tufts: +2\ngroups: +2\nfills: +1\n  fill 1 \"back\": N=2 crown=0 neck=4\ntotal tufts: +8\n")
# Hair inside the head (docs/method.md, "Hair inside the head"): the samples kept outside the
# head have none, the spirals of styles-curls and styles-hairstyle included (their strokes
# lifted for the spiral's reach, docs/method.md, "Keeping hair outside the head"); Fig. 11 (e),
# the paper's rigid rotation into the nape, has some.
foreach(sample anime-bob anime-fill styles-curls styles-hairstyle styles-shapes styles-twists)
  tuft_add_cli_test(NAME cli.${sample}.info.inside
    ARGS info ${TUFT_TEST_DATA_DIR}/samples/${sample}.tuft.json
    EXPECT_STDOUT "\ninside head: none\n$")
endforeach()
tuft_add_cli_test(NAME cli.fig11e.info.inside
  ARGS info ${TUFT_TEST_DATA_DIR}/samples/fig11e.tuft.json
  EXPECT_STDOUT "\ninside head: 9\\.21% of the points \\(493 in 8 tufts\\), up to 4\\.84 deeper than the tube's radius\n$")
# On the sphere: one tuft over the head, one whose stroke goes through it (12 of its swept
# points, 0.93 % of all, up to 0.40 deeper than the tube's radius); kept outside, none.
tuft_add_cli_test(NAME cli.through-head.info.inside
  ARGS info ${projects}/through-head.tuft.json
  EXPECT_STDOUT "\ninside head: 0\\.932% of the points \\(12 in 1 tuft\\), up to 0\\.403 deeper than the tube's radius\n$")
tuft_add_cli_test(NAME cli.through-head.info.json.inside
  ARGS info ${projects}/through-head.tuft.json --json
  EXPECT_STDOUT "\n  \"inside\": {\n    \"points\": 12,\n    \"fraction\": 0\\.0093167[0-9]*,\n    \"worstDepth\": 0\\.40255[0-9]*,\n    \"tufts\": \\[\n      {\n        \"id\": 2,\n        \"points\": 12,")
tuft_add_cli_test(NAME cli.kept-outside.info.inside
  ARGS info ${projects}/kept-outside.tuft.json
  EXPECT_STDOUT "\ninside head: none\n$")
tuft_add_cli_test(NAME cli.kept-outside.info.json.inside
  ARGS info ${projects}/kept-outside.tuft.json --json
  EXPECT_STDOUT "\n  \"inside\": {\n    \"points\": 0,\n    \"fraction\": 0\\.0,\n    \"worstDepth\": 0\\.0,\n    \"tufts\": \\[\\]\n  }\n}\n$")
# Baking keeps the head file findable: a copy of the project is baked into the folder above
# it, so head.path becomes "tiny-copy/sphere-head.obj". The baked project loads again, with
# the 6 generated tufts as plain tufts and no fill.
configure_file(${tiny} ${out}/tiny-copy/tiny.tuft.json COPYONLY)
configure_file(${projects}/sphere-head.obj ${out}/tiny-copy/sphere-head.obj COPYONLY)
tuft_add_cli_test(NAME cli.tiny.bake
  ARGS bake ${out}/tiny-copy/tiny.tuft.json -o ${out}/tiny.baked.tuft.json
  EXPECT_STDOUT "^wrote .*/tiny\\.baked\\.tuft\\.json: 8 tufts, 1 fills baked\n$"
  EXPECT_FILE ${out}/tiny.baked.tuft.json)
tuft_add_cli_test(NAME cli.tiny.bake.reload
  ARGS info ${out}/tiny.baked.tuft.json
  EXPECT_STDOUT "head: +file tiny-copy/sphere-head\\.obj\nuser tufts: +8\nfills: +0\ntotal tufts: +8\n")
set_tests_properties(cli.tiny.bake PROPERTIES FIXTURES_SETUP tiny_baked)
set_tests_properties(cli.tiny.bake.reload PROPERTIES FIXTURES_REQUIRED tiny_baked)
# A head file cannot be left outside the folder of the baked project.
tuft_add_cli_test(NAME cli.error.bake-head-outside ARGS bake ${tiny} -o ${out}/tiny-elsewhere.tuft.json
  EXPECT_EXIT 2
  EXPECT_STDERR "^tuft: .*/tiny-elsewhere\\.tuft\\.json: the head file .*/sphere-head\\.obj would lie outside the project's folder"
  NO_FILE ${out}/tiny-elsewhere.tuft.json)
tuft_add_cli_test(NAME cli.tiny.render.options DISPLAY
  ARGS render ${tiny} -o ${out}/tiny-options.png --size 90x60 --view top --no-head --style wireframe
  EXPECT_STDOUT "^wrote .*tiny-options\\.png \\(90x60, top\\)\n$"
  EXPECT_FILE ${out}/tiny-options.png)
# The toon style (cel shading and outlines): accepted, listed in the help, and really another
# picture: the toon back view of the small project does not pass for its shaded baseline.
tuft_add_cli_test(NAME cli.tiny.render.toon DISPLAY
  ARGS render ${tiny} -o ${out}/tiny-toon.png --size 90x60 --view back --style toon
  EXPECT_STDOUT "^wrote .*tiny-toon\\.png \\(90x60, back\\)\n$"
  EXPECT_FILE ${out}/tiny-toon.png)
tuft_add_cli_test(NAME cli.tiny.render.toon-no-head DISPLAY
  ARGS render ${tiny} -o ${out}/tiny-toon-hair.png --size 90x60 --no-head --style toon
  EXPECT_STDOUT "^wrote .*tiny-toon-hair\\.png \\(90x60, three-quarter\\)\n$"
  EXPECT_FILE ${out}/tiny-toon-hair.png)
tuft_add_cli_test(NAME cli.render.help-lists-toon ARGS render --help
  EXPECT_STDOUT "--style TEXT:{shaded,flat,wireframe,toon}=shaded\n +hair drawing style.*toon")
tuft_add_cli_test(NAME cli.render.bad-style ARGS render ${tiny} -o ${out}/bad-style.png --style cel
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: --style: cel not in {shaded,flat,wireframe,toon}"
  NO_FILE ${out}/bad-style.png)

# --- The command line itself ---------------------------------------------------------------
tuft_add_cli_test(NAME cli.version ARGS --version EXPECT_STDOUT "^tuft ${PROJECT_VERSION}\n$")
tuft_add_cli_test(NAME cli.help ARGS --help EXPECT_STDOUT "export.*render.*info.*bake")
tuft_add_cli_test(NAME cli.no-command EXPECT_EXIT 2
  EXPECT_STDERR "^tuft: A subcommand is required")
tuft_add_cli_test(NAME cli.unknown-command ARGS frobnicate ${tiny} EXPECT_EXIT 2
  EXPECT_STDERR "^tuft: unknown command \"frobnicate\"; use export, render, info, bake or swing")
tuft_add_cli_test(NAME cli.export.no-output ARGS export ${tiny} EXPECT_EXIT 2
  EXPECT_STDERR "^tuft: --output is required")
tuft_add_cli_test(NAME cli.render.bad-size ARGS render ${tiny} -o ${out}/bad-size.png --size 12
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: --size \"12\": expected WIDTHxHEIGHT"
  NO_FILE ${out}/bad-size.png)
tuft_add_cli_test(NAME cli.render.huge-size ARGS render ${tiny} -o ${out}/huge.png --size 9000x10
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: --size \"9000x10\": each side must be 1\\.\\.8192 pixels"
  NO_FILE ${out}/huge.png)
tuft_add_cli_test(NAME cli.render.bad-view ARGS render ${tiny} -o ${out}/bad-view.png --view side
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: --view: side not in" NO_FILE ${out}/bad-view.png)
tuft_add_cli_test(NAME cli.render.threshold-needs-baseline
  ARGS render ${tiny} -o ${out}/t.png --threshold 0.2
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: --threshold requires --baseline" NO_FILE ${out}/t.png)
# Values of 100 000 characters (docs/cli.md, "Exit status and errors"): every option that takes
# a value other than a file, a stray argument and a command are repeated as their first 40
# bytes, "..." and their length, so that the message is one short line (they were repeated
# whole: 100 000 characters on stderr). A path is repeated whole up to the 4 096 bytes a path may
# have (two names of 200 characters below), a longer one as a value.
string(REPEAT "1" 100000 long)
string(REPEAT "a" 200 name_a)
string(REPEAT "b" 200 name_b)
set(cut "1111111111111111111111111111111111111111\\.\\.\\. \\(100000 bytes\\)")
set(help "\\(see tuft --help\\)")
foreach(case
    "threads|--threads: Value ${cut} not in range 0 to 1024 ${help}|--threads;${long};info;${tiny}"
    "max-triangles|--max-triangles: ${cut} is not a number of triangles from 1 to 700000000 ${help}|export;${tiny};-o;${out}/long.vtp;--max-triangles;${long}"
    "sides|--sides: Value ${cut} not in range 3 to 64 ${help}|export;${tiny};-o;${out}/long.vtp;--sides;${long}"
    "samples|--samples: Value ${cut} not in range 1 to 64 ${help}|export;${tiny};-o;${out}/long.vtp;--samples;${long}"
    "size|--size \"${cut}\": expected WIDTHxHEIGHT in pixels, e\\.g\\. 800x600|render;${tiny};-o;${out}/long.png;--size;${long}"
    "size-equals|--size \"1x11111111111111111111111111111111111111\\.\\.\\. \\(100003 bytes\\)\": expected WIDTHxHEIGHT in pixels, e\\.g\\. 800x600|render;${tiny};-o;${out}/long.png;--size=1x1${long}"
    "view|--view: ${cut} not in \\{front,back,left,right,top,three-quarter\\} ${help}|render;${tiny};-o;${out}/long.png;--view;${long}"
    "style|--style: ${cut} not in \\{shaded,flat,wireframe,toon\\} ${help}|render;${tiny};-o;${out}/long.png;--style;${long}"
    "threshold|--threshold: ${cut} is not a finite number of 0 or more ${help}|render;${tiny};-o;${out}/long.png;--baseline;${out}/long-baseline.png;--threshold;${long}"
    "swing-time|--swing-time: ${cut} is not a time from 0 to 600 seconds ${help}|render;${tiny};-o;${out}/long.png;--swing-time;${long}"
    "frames|--frames: Value ${cut} not in range 0 to 36000 ${help}|swing;${tiny};--frames;${long}"
    "dt|--dt: ${cut} is not a time step of more than 0 and at most 1 second ${help}|swing;${tiny};--dt;${long}"
    "amplitude|--amplitude: ${cut} is not an angle from 0 to 90 degrees ${help}|swing;${tiny};--amplitude;${long}"
    "period|--period: ${cut} is not a period of more than 0 and at most 3600 seconds ${help}|swing;${tiny};--period;${long}"
    "stray-argument|The following argument was not expected: ${cut} ${help}|info;${tiny};${long}"
    "command|unknown command \"${cut}\". use export, render, info, bake or swing ${help}|${long};${tiny}"
    "project-path|${cut}: cannot read: File name too long|info;${long}")
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 name)
  list(GET case 1 message)
  list(SUBLIST case 2 -1 args)
  tuft_add_cli_test(NAME cli.error.long-value.${name} ARGS ${args}
    EXPECT_EXIT 2 EXPECT_STDERR "^tuft: ${message}\n$")
endforeach()
tuft_add_cli_test(NAME cli.error.long-value.output-path ARGS export ${tiny} -o ${long}.vtp
  EXPECT_EXIT 1 EXPECT_STDERR "^tuft: cannot write 1111111111111111111111111111111111111111\\.\\.\\. \\(100004 bytes\\): File name too long\n$")
tuft_add_cli_test(NAME cli.error.long-value.path-kept-whole
  ARGS info ${out}/${name_a}/${name_b}.tuft.json
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: [^\n]*/${name_a}/${name_b}\\.tuft\\.json: no such file\n$")
unset(long)

# --- Bad input: exit 2, the file and the problem named, nothing written -----------------------
tuft_add_cli_test(NAME cli.error.bad-d ARGS export ${projects}/bad-d.tuft.json -o ${out}/bad-d.vtp
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: .*/bad-d\\.tuft\\.json: tufts\\[1\\]\\.d: 0 is outside 1\\.\\.100\n$"
  NO_FILE ${out}/bad-d.vtp)
tuft_add_cli_test(NAME cli.error.missing-head
  ARGS render ${projects}/missing-head.tuft.json -o ${out}/missing-head.png
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: .*/missing-head\\.tuft\\.json: head\\.path: no such file 'no-such-head\\.obj'\n$"
  NO_FILE ${out}/missing-head.png)
tuft_add_cli_test(NAME cli.error.bad-json ARGS info ${projects}/bad-json.tuft.json
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: .*/bad-json\\.tuft\\.json: line [0-9]+, column [0-9]+: syntax error")
tuft_add_cli_test(NAME cli.error.bad-json.bake
  ARGS bake ${projects}/bad-json.tuft.json -o ${out}/bad-json.baked.tuft.json
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: .*/bad-json\\.tuft\\.json: line [0-9]+"
  NO_FILE ${out}/bad-json.baked.tuft.json)
tuft_add_cli_test(NAME cli.error.missing-project
  ARGS export ${projects}/no-such-project.tuft.json -o ${out}/no-such-project.vtp
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: .*/no-such-project\\.tuft\\.json: no such file\n$"
  NO_FILE ${out}/no-such-project.vtp)
tuft_add_cli_test(NAME cli.error.project-is-folder ARGS info ${projects}
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: .*/projects: is a directory\n$")
tuft_add_cli_test(NAME cli.error.unknown-extension ARGS export ${tiny} -o ${out}/tiny.dae
  EXPECT_EXIT 2
  EXPECT_STDERR "^tuft: .*/tiny\\.dae: unknown file type \"\\.dae\"; supported: \\.vtp, \\.ply, \\.obj, \\.stl, \\.gltf, \\.glb, \\.fbx\n$"
  NO_FILE ${out}/tiny.dae)

# --- Failures outside the input: exit 1, nothing written -----------------------------------
tuft_add_cli_test(NAME cli.error.output-folder-missing
  ARGS export ${tiny} -o ${out}/missing-folder/tiny.vtp
  EXPECT_EXIT 1
  EXPECT_STDERR "^tuft: cannot write .*/missing-folder/tiny\\.vtp: folder .*/missing-folder does not exist\n$"
  NO_FILE ${out}/missing-folder/tiny.vtp)
tuft_add_cli_test(NAME cli.error.render-output-folder-missing
  ARGS render ${tiny} -o ${out}/missing-folder/tiny.png
  EXPECT_EXIT 1 EXPECT_STDERR "^tuft: cannot write .*/missing-folder/tiny\\.png: folder "
  NO_FILE ${out}/missing-folder/tiny.png)
tuft_add_cli_test(NAME cli.error.bake-output-folder-missing
  ARGS bake ${tiny} -o ${out}/missing-folder/tiny.tuft.json
  EXPECT_EXIT 1 EXPECT_STDERR "^tuft: cannot write .*/missing-folder/tiny\\.tuft\\.json: folder "
  NO_FILE ${out}/missing-folder/tiny.tuft.json)
tuft_add_cli_test(NAME cli.error.unwritable-folder ARGS export ${tiny} -o /proc/tiny.stl
  EXPECT_EXIT 1 EXPECT_STDERR "^tuft: cannot write /proc/tiny\\.stl: " NO_FILE /proc/tiny.stl)
tuft_add_cli_test(NAME cli.error.no-display NO_DISPLAY
  ARGS render ${tiny} -o ${out}/no-display.png
  EXPECT_EXIT 1
  EXPECT_STDERR "^tuft: cannot render .*tiny\\.tuft\\.json: no X display \\(DISPLAY is not set\\); .*xvfb-run -a tuft render .*app/cli/osmesa_render\\.py .*OSMesa \\(docs/interop\\.md\\)\n$"
  NO_FILE ${out}/no-display.png)

# --- Comparison with a baseline: exit 3, the picture always written --------------------------
tuft_add_cli_test(NAME cli.baseline.missing DISPLAY
  ARGS render ${tiny} -o ${out}/no-baseline.png --size 64x64 --baseline ${out}/no-such-baseline.png
  EXPECT_EXIT 3
  EXPECT_STDERR "tuft: no baseline .*/no-such-baseline\\.png; the rendered picture is at .*/no-baseline\\.png\n$"
  EXPECT_FILE ${out}/no-baseline.png NO_FILE ${out}/no-such-baseline.png)
set(tiny_baseline ${PROJECT_SOURCE_DIR}/tests/baselines/tiny-back.png)
if(EXISTS ${tiny_baseline})
  tuft_add_cli_test(NAME cli.baseline.matches DISPLAY
    ARGS render ${tiny} -o ${out}/tiny-back.png --size 400x400 --view back --baseline ${tiny_baseline}
    EXPECT_STDOUT "compared with .*tiny-back\\.png: error [0-9.e-]+, threshold 0\\.15, picture 400x400, baseline 400x400: passed\n$"
    EXPECT_FILE ${out}/tiny-back.png)
  tuft_add_cli_test(NAME cli.baseline.differs DISPLAY
    ARGS render ${tiny} -o ${out}/tiny-front.png --size 400x400 --view front --baseline ${tiny_baseline}
    EXPECT_EXIT 3
    EXPECT_STDOUT "error [0-9.e+]+, threshold 0\\.15, picture 400x400, baseline 400x400: FAILED\n$"
    EXPECT_STDERR "^tuft: .*tiny-front\\.png differs from baseline .*tiny-back\\.png: error [0-9.e+]+ > threshold 0\\.15 \\(picture 400x400, baseline 400x400\\)\n$"
    EXPECT_FILE ${out}/tiny-front.png)
  tuft_add_cli_test(NAME cli.baseline.other-size DISPLAY
    ARGS render ${tiny} -o ${out}/tiny-small.png --size 200x100 --view back --baseline ${tiny_baseline} --threshold 1e9
    EXPECT_EXIT 3
    EXPECT_STDERR "^tuft: .*tiny-small\\.png and baseline .*tiny-back\\.png differ in size \\(picture 200x100, baseline 400x400\\)\n$"
    EXPECT_FILE ${out}/tiny-small.png)
  tuft_add_cli_test(NAME cli.baseline.toon-is-not-shaded DISPLAY
    ARGS render ${tiny} -o ${out}/tiny-back-toon.png --size 400x400 --view back --style toon --baseline ${tiny_baseline}
    EXPECT_EXIT 3
    EXPECT_STDERR "^tuft: .*tiny-back-toon\\.png differs from baseline .*tiny-back\\.png: error [0-9.e+]+ > threshold 0\\.15 \\(picture 400x400, baseline 400x400\\)\n$"
    EXPECT_FILE ${out}/tiny-back-toon.png)
endif()

# --- Game formats, triangle budgets and the head (docs/interop.md) ---------------------------
# The samples are written in every format by tests/interop, which reads them back too.
foreach(format gltf glb fbx)
  tuft_add_cli_test(NAME cli.tiny.export.${format}
    ARGS export ${tiny} -o ${out}/tiny.${format}
    EXPECT_STDOUT "^wrote .*/tiny\\.${format}( and [^ ]*\\.bin)?: 8 tufts, [1-9][0-9]* points, [1-9][0-9]* triangles\n$"
    EXPECT_FILE ${out}/tiny.${format})
endforeach()
# A .gltf comes with its buffer beside it, named by its content (docs/interop.md); the tool says
# which. The name is the same on every run of the same hairstyle.
tuft_add_cli_test(NAME cli.tiny.export.gltf-and-bin
  ARGS export ${tiny} -o ${out}/tiny-pair.gltf
  EXPECT_STDOUT "^wrote [^ ]*/tiny-pair\\.gltf and [^ ]*/tiny-pair\\.[0-9a-f]+\\.bin: 8 tufts"
  EXPECT_FILE ${out}/tiny-pair.gltf)
# The head: 162 points and 320 triangles of sphere-head.obj, as its own node or TuftId -1.
foreach(format gltf vtp)
  tuft_add_cli_test(NAME cli.tiny.export.with-head.${format}
    ARGS export ${tiny} -o ${out}/tiny-head.${format} --with-head
    EXPECT_STDOUT "^wrote .*/tiny-head\\.${format}( and [^ ]*\\.bin)?: 8 tufts, [1-9][0-9]* points, [1-9][0-9]* triangles, and the head: 162 points, 320 triangles\n$"
    EXPECT_FILE ${out}/tiny-head.${format})
endforeach()
# Eight tufts of 4 control points: 2 uniform samples per segment give 2 * 4 - 1 = 7 rings each,
# 56 rings of 5 sides: 2 * 5 * 56 = 560 triangles and 56 * 5 + 2 * 8 = 296 points.
tuft_add_cli_test(NAME cli.tiny.export.sides-and-samples
  ARGS export ${tiny} -o ${out}/tiny-uniform.glb --sides 5 --samples 2
  EXPECT_STDOUT "^sweep: 5 sides, uniform sampling \\(2 samples per segment, no refinement\\): 560 triangles\nwrote .*/tiny-uniform\\.glb: 8 tufts, 296 points, 560 triangles\n$"
  EXPECT_FILE ${out}/tiny-uniform.glb)
# Budgets: at most N triangles and at least 75% of N (the ranges in the patterns).
tuft_add_cli_test(NAME cli.tiny.export.budget-600
  ARGS export ${tiny} -o ${out}/tiny-600.glb --max-triangles 600
  EXPECT_STDOUT "^sweep: [0-9]+ sides, [a-z]+ sampling \\([^)]*\\): (4[5-9][0-9]|5[0-9][0-9]|600) triangles \\([0-9.]+% of --max-triangles 600\\)\nwrote .*: 8 tufts, [0-9]+ points, (4[5-9][0-9]|5[0-9][0-9]|600) triangles\n$"
  EXPECT_FILE ${out}/tiny-600.glb)
tuft_add_cli_test(NAME cli.anime-bob.export.budget-3000
  ARGS export ${TUFT_TEST_DATA_DIR}/samples/anime-bob.tuft.json -o ${out}/anime-bob-3000.fbx --max-triangles 3000
  EXPECT_STDOUT "^sweep: [0-9]+ sides, [a-z]+ sampling \\([^)]*\\): (22[5-9][0-9]|2[3-9][0-9][0-9]|3000) triangles \\([0-9.]+% of --max-triangles 3000\\)\nwrote .*: 40 tufts, [0-9]+ points, (22[5-9][0-9]|2[3-9][0-9][0-9]|3000) triangles\n$"
  EXPECT_FILE ${out}/anime-bob-3000.fbx)
# 3 sides, one sample per segment: 8 tufts of 3 rings, 2 * 3 * 24 = 144 triangles at least.
tuft_add_cli_test(NAME cli.error.budget-too-small
  ARGS export ${tiny} -o ${out}/tiny-100.glb --max-triangles 100
  EXPECT_EXIT 2
  EXPECT_STDERR "^tuft: a budget of 100 triangles is below the 144 triangles of the coarsest sweep of this hairstyle \\(8 tufts, 3 sides, 1 sample per segment\\)\n$"
  NO_FILE ${out}/tiny-100.glb)
tuft_add_cli_test(NAME cli.error.budget-fixed-too-small
  ARGS export ${tiny} -o ${out}/tiny-fixed.gltf --max-triangles 1000 --sides 8 --samples 3
  EXPECT_EXIT 2
  EXPECT_STDERR "^tuft: a budget of 1000 triangles is below the 1408 triangles .*\\(8 tufts, 8 sides, 3 samples per segment\\)\n$"
  NO_FILE ${out}/tiny-fixed.gltf ${out}/tiny-fixed.bin)
# Budgets above the triangles a sweep may make (kMaxHairTriangles, 50 million), up to the most
# the option takes: the densest settings the search has, as for any budget they fit in (a
# budget was once taken beyond the limit, so that the search chose settings the sweep refused).
# Each takes a fraction of a second; the TIMEOUT is a bound, not a measure.
foreach(budget 60000000 700000000)
  if(budget EQUAL 60000000)
    set(share "0\\.423")
  else()
    set(share "0\\.0363")
  endif()
  tuft_add_cli_test(NAME cli.tiny.export.budget-${budget}
    ARGS export ${tiny} -o ${out}/tiny-${budget}.glb --max-triangles ${budget}
    EXPECT_STDOUT "^sweep: 64 sides, adaptive sampling \\(max angle 1 degrees, radius tolerance 0\\.00333, 4 samples per segment, up to 6 refinements\\): 253952 triangles \\(${share}% of --max-triangles ${budget}\\)\nwrote .*/tiny-${budget}\\.glb: 8 tufts, 126992 points, 253952 triangles\n$"
    EXPECT_FILE ${out}/tiny-${budget}.glb)
  set_tests_properties(cli.tiny.export.budget-${budget} PROPERTIES TIMEOUT 120)
endforeach()
# The same on a sample of 40 tufts (once a search of 9 s that ended blaming settings it had
# chosen itself): the densest settings, 1.3 million triangles, in about a second.
tuft_add_cli_test(NAME cli.anime-bob.export.budget-60000000
  ARGS export ${TUFT_TEST_DATA_DIR}/samples/anime-bob.tuft.json -o ${out}/anime-bob-60000000.vtp
    --max-triangles 60000000
  EXPECT_STDOUT "^sweep: 64 sides, adaptive sampling \\(max angle 1 degrees, radius tolerance 0\\.00333, 4 samples per segment, up to 6 refinements\\): 1289984 triangles \\(2\\.15% of --max-triangles 60000000\\)\nwrote .*/anime-bob-60000000\\.vtp: 40 tufts, 645072 points, 1289984 triangles\n$"
  EXPECT_STDERR "^$" EXPECT_FILE ${out}/anime-bob-60000000.vtp)
set_tests_properties(cli.anime-bob.export.budget-60000000 PROPERTIES TIMEOUT 120)
tuft_add_cli_test(NAME cli.error.budget-too-large ARGS export ${tiny} -o ${out}/tiny-y.glb --max-triangles 700000001
  EXPECT_EXIT 2
  EXPECT_STDERR "^tuft: --max-triangles: 700000001 is not a number of triangles from 1 to 700000000"
  NO_FILE ${out}/tiny-y.glb)
tuft_add_cli_test(NAME cli.error.budget-not-a-number ARGS export ${tiny} -o ${out}/tiny-x.glb --max-triangles 1e4
  EXPECT_EXIT 2
  EXPECT_STDERR "^tuft: --max-triangles: 1e4 is not a number of triangles from 1 to 700000000"
  NO_FILE ${out}/tiny-x.glb)
tuft_add_cli_test(NAME cli.error.sides-out-of-range ARGS export ${tiny} -o ${out}/tiny-s.glb --sides 2
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: --sides: Value 2 not in range 3 to 64" NO_FILE ${out}/tiny-s.glb)
tuft_add_cli_test(NAME cli.error.samples-out-of-range ARGS export ${tiny} -o ${out}/tiny-k.glb --samples 65
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: --samples: Value 65 not in range 1 to 64" NO_FILE ${out}/tiny-k.glb)
tuft_add_cli_test(NAME cli.error.gltf-folder-missing
  ARGS export ${tiny} -o ${out}/missing-folder/tiny.gltf
  EXPECT_EXIT 1
  EXPECT_STDERR "^tuft: cannot write .*/missing-folder/tiny\\.gltf: folder .*/missing-folder does not exist\n$"
  NO_FILE ${out}/missing-folder/tiny.gltf ${out}/missing-folder/tiny.bin)
tuft_add_cli_test(NAME cli.error.fbx-unwritable-folder ARGS export ${tiny} -o /proc/tiny.fbx
  EXPECT_EXIT 1 EXPECT_STDERR "^tuft: cannot write /proc/tiny\\.fbx: " NO_FILE /proc/tiny.fbx)

# --- tuft swing and render --swing-time (docs/cli.md, docs/rig.md) -------------------------
# At rest nothing has moved; lock 1's root joint is its first control point (cm, Z up) in the
# glTF frame (metres, Y up): (4.0958, 7.0941, 5.7358) -> (0.040958, 0.057358, -0.070941).
tuft_add_cli_test(NAME cli.swing.rest ARGS swing ${tiny} --frames 0
  EXPECT_STDOUT "^swing: .*tiny\\.tuft\\.json: 8 tufts, 0 frames of 16\\.67 ms, the head rocking 20 degrees every 1\\.2 s\ntips \\(cm\\): [^\n]*\n  tuft 1 \"lock 1\": 5 joints, travel 0\\.00, swing 0\\.00\n.*most: travel 0\\.00 cm, swing 0\\.00 cm\n$")
tuft_add_cli_test(NAME cli.swing.json ARGS swing ${tiny} --frames 0 --json
  EXPECT_STDOUT "^{\"dt\":0\\.016666666666666666,\"frames\":0,\"amplitudeDegrees\":20\\.0,\"period\":1\\.2,\"head\":\\[[^]]*\\],\"chains\":\\[{\"tuft\":1,\"joints\":5},.*\"positions\":\\[\\[\\[\\[0\\.040957999999999994,0\\.057358000000000006,-0\\.070941\\],")
# Half a rock (0.5 s): the exact tip travel of lock 1 and the largest of the project.
tuft_add_cli_test(NAME cli.swing.moves ARGS swing ${tiny} --frames 30
  EXPECT_STDOUT "\n  tuft 1 \"lock 1\": 5 joints, travel 3\\.71, swing 2\\.25\n.*\nmost: travel 4\\.73 cm, swing 4\\.57 cm\n$")
tuft_add_cli_test(NAME cli.error.swing-frames ARGS swing ${tiny} --frames 36001
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: --frames: Value 36001 not in range 0 to 36000 \\(see tuft --help\\)\n$")
tuft_add_cli_test(NAME cli.error.swing-dt ARGS swing ${tiny} --dt nan
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: --dt: nan is not a time step of more than 0 and at most 1 second \\(see tuft --help\\)\n$")
tuft_add_cli_test(NAME cli.error.swing-missing ARGS swing ${out}/no-such.tuft.json
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: .*/no-such\\.tuft\\.json: no such file\n$")
tuft_add_cli_test(NAME cli.error.render-swing-time ARGS render ${tiny} -o ${out}/tiny-swing-bad.png --swing-time -1
  EXPECT_EXIT 2 EXPECT_STDERR "^tuft: --swing-time: -1 is not a time from 0 to 600 seconds \\(see tuft --help\\)\n$"
  NO_FILE ${out}/tiny-swing-bad.png)
# At time 0 the picture is the rest picture to the pixel (the same framing, the identity pose);
# at 0.3 s (the head turned 20 degrees, the hair behind it) it is not.
tuft_add_cli_test(NAME cli.render.swing-rest-picture DISPLAY
  ARGS render ${tiny} -o ${out}/tiny-swing-rest.png --size 160x120 --view front
  EXPECT_FILE ${out}/tiny-swing-rest.png)
tuft_add_cli_test(NAME cli.render.swing-time-0 DISPLAY
  ARGS render ${tiny} -o ${out}/tiny-swing-0.png --size 160x120 --view front --swing-time 0
    --baseline ${out}/tiny-swing-rest.png --threshold 0
  EXPECT_STDOUT "\ncompared with .*: error 0, threshold 0, picture 160x120, baseline 160x120: passed\n$")
tuft_add_cli_test(NAME cli.render.swing-time-moves DISPLAY
  ARGS render ${tiny} -o ${out}/tiny-swing-03.png --size 160x120 --view front --swing-time 0.3
    --baseline ${out}/tiny-swing-rest.png --threshold 0
  EXPECT_EXIT 3 EXPECT_STDOUT ": FAILED\n$")
# Appended: the display fixture is required already.
set_property(TEST cli.render.swing-rest-picture APPEND PROPERTY FIXTURES_SETUP tiny_swing_rest)
set_property(TEST cli.render.swing-time-0 cli.render.swing-time-moves APPEND PROPERTY
  FIXTURES_REQUIRED tiny_swing_rest)
