# cmake -DTUFT=<tuft> -DOUTPUT=<tuft.1> -DVERSION=<x.y.z> -P make-tuft-man.cmake
# Writes the tuft(1) man page from the program's own help: `tuft --help` for the synopsis, the
# description, the global options and the list of subcommands, then `tuft <subcommand> --help`
# for each one's arguments and options. A new subcommand or option is in the page at the next
# build; tests/install/check-man.cmake checks that every one is.
cmake_minimum_required(VERSION 3.21)

# Roff-safe text: backslashes as \e, minus signs as \-, a leading dot or quote escaped (and the
# semicolons, kept out of CMake's lists while parsing, back).
function(roff_escape text out)
  string(REPLACE "<semicolon>" ";" text "${text}")
  string(REPLACE "\\" "\\e" text "${text}")
  string(REPLACE "-" "\\-" text "${text}")
  if(text MATCHES "^[.']")
    set(text "\\&${text}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

function(run_help out)
  execute_process(COMMAND ${TUFT} ${ARGN} --help OUTPUT_VARIABLE help RESULT_VARIABLE rc
    ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${TUFT} ${ARGN} --help failed (${rc}): ${err}")
  endif()
  string(REPLACE ";" "<semicolon>" help "${help}")
  set(${out} "${help}" PARENT_SCOPE)
endfunction()

# The entries of one section ("Options:", "Positionals:", "Subcommands:") of CLI11's help: a
# list of "name<TAB>description". CLI11 writes a name in columns 3..30 and its description
# from column 31, or, when the name is longer, the description on the next lines.
function(help_section help section out)
  string(REPLACE "\n" ";" lines "${help}")
  set(in FALSE)
  set(entries "")
  set(name "")
  set(description "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^[A-Za-z].*:$")
      if(in AND NOT name STREQUAL "")
        list(APPEND entries "${name}\t${description}")
        set(name "")
      endif()
      set(in FALSE)
      if(line STREQUAL "${section}:")
        set(in TRUE)
      endif()
      continue()
    endif()
    if(NOT in OR line STREQUAL "")
      continue()
    endif()
    if(line MATCHES "^                              ")
      string(STRIP "${line}" more)
      string(STRIP "${description} ${more}" description)
    elseif(line MATCHES "^  [^ ]")
      if(NOT name STREQUAL "")
        list(APPEND entries "${name}\t${description}")
      endif()
      string(LENGTH "${line}" length)
      set(split FALSE)
      if(length GREATER 30)
        string(SUBSTRING "${line}" 29 1 gap)
        if(gap STREQUAL " ")
          set(split TRUE)
        endif()
      endif()
      if(split)
        string(SUBSTRING "${line}" 2 28 name)
        string(SUBSTRING "${line}" 30 -1 description)
      else()
        string(SUBSTRING "${line}" 2 -1 name)
        set(description "")
      endif()
      string(STRIP "${name}" name)
      string(STRIP "${description}" description)
    endif()
  endforeach()
  if(in AND NOT name STREQUAL "")
    list(APPEND entries "${name}\t${description}")
  endif()
  set(${out} "${entries}" PARENT_SCOPE)
endfunction()

# ".TP" paragraphs, the name in bold up to its first space (the option), the rest as given.
function(entries_roff entries out)
  set(text "")
  foreach(entry IN LISTS entries)
    string(REGEX REPLACE "\t.*" "" name "${entry}")
    string(REGEX REPLACE "^[^\t]*\t" "" description "${entry}")
    string(REGEX MATCH "^[^ ]+" head "${name}")
    string(LENGTH "${head}" head_length)
    string(SUBSTRING "${name}" ${head_length} -1 rest)
    roff_escape("${head}" head)
    roff_escape("${rest}" rest)
    roff_escape("${description}" description)
    string(APPEND text ".TP\n\\fB${head}\\fR${rest}\n${description}\n")
  endforeach()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

run_help(main)
string(REGEX MATCH "^[^\n]*" summary "${main}")
string(REGEX REPLACE "^tuft: " "" summary "${summary}")
roff_escape("${summary}" summary_roff)
help_section("${main}" "Options" global_options)
help_section("${main}" "Subcommands" subcommands)
entries_roff("${global_options}" global_roff)

set(synopsis "")
set(commands "")
foreach(entry IN LISTS subcommands)
  string(REGEX REPLACE "\t.*" "" sub "${entry}")
  run_help(help ${sub})
  string(REGEX MATCH "Usage: [^\n]*" usage "${help}")
  string(REGEX REPLACE "^Usage: tuft " "" usage "${usage}")
  string(REGEX MATCH "^[^\n]*" what "${help}")
  roff_escape("${usage}" usage)
  roff_escape("${what}" what)
  string(APPEND synopsis ".br\n\\fBtuft\\fR [\\fIglobal options\\fR] ${usage}\n")
  help_section("${help}" "Positionals" positionals)
  help_section("${help}" "Options" options)
  entries_roff("${positionals}" positionals_roff)
  entries_roff("${options}" options_roff)
  string(APPEND commands ".SS tuft ${usage}\n${what}.\n${positionals_roff}${options_roff}")
endforeach()

string(TOUPPER "${VERSION}" version)
file(WRITE "${OUTPUT}.tmp" ".\\\" Generated from `tuft --help` by packaging/man/make-tuft-man.cmake: do not edit.
.TH TUFT 1 \"\" \"tuft ${VERSION}\" \"User Commands\"
.SH NAME
tuft \\- ${summary_roff}
.SH SYNOPSIS
\\fBtuft\\fR \\fB\\-\\-help\\fR | \\fB\\-\\-version\\fR
${synopsis}.SH DESCRIPTION
\\fBtuft\\fR models hair as tufts, the way the paper \\fINPR Hair Modeling by Controlling the
Shape of Tufts\\fR (Shimosoyama, Yamamoto, Noma) describes: each tuft is a stroke of control
points planted on a head and swept into a tube that swells from the root and narrows to the
tip, and fills generate tufts between two tufts. A hairstyle is a project file
(\\fI*.tuft.json\\fR), made with \\fBtuft\\-modeler\\fR(1); \\fBtuft\\fR exports, renders,
inspects and bakes it.
.SH GLOBAL OPTIONS
${global_roff}.SH COMMANDS
${commands}.SH EXIT STATUS
.TP
.B 0
success
.TP
.B 1
a failure other than bad input (a file that cannot be written, no display to render on)
.TP
.B 2
bad input: a project, head or option that is refused; the one line on standard error names
the file and the problem
.TP
.B 3
\\fBrender \\-\\-baseline\\fR: the picture differs from the baseline, or the baseline does not
exist
.PP
No partial output file is left behind on failure.
.SH ENVIRONMENT
.TP
.B TUFT_DATA_DIR
the folder of the bundled heads and samples, instead of the installed one
.TP
.B DISPLAY
\\fBrender\\fR draws offscreen, but through an X server; without a display run it as
\\fBxvfb\\-run \\-a tuft render\\fR ...
.SH FILES
.TP
.I <prefix>/share/tuft/heads
the bundled heads that projects name (the mannequin)
.TP
.I <prefix>/share/tuft/samples
sample hairstyles
.SH EXAMPLES
.nf
tuft info /usr/share/tuft/samples/anime\\-bob.tuft.json
tuft export /usr/share/tuft/samples/anime\\-bob.tuft.json \\-o hair.glb
xvfb\\-run \\-a tuft render /usr/share/tuft/samples/anime\\-bob.tuft.json \\-o hair.png
tuft bake /usr/share/tuft/samples/fig11g.tuft.json \\-o baked.tuft.json
.fi
.SH SEE ALSO
\\fBtuft\\-modeler\\fR(1); the documentation in \\fI<prefix>/share/doc/tuft\\fR.
")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
