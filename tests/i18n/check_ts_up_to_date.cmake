# cmake -DLUPDATE=… -DLRELEASE=… -DTS_FILES=a.ts|b.ts -DSOURCES=file|file -DOPTIONS=opt|opt
#       -DINCLUDE=project-root -DWORK_DIR=… -P check_ts_up_to_date.cmake
# (Problems are collected in one string, not a list: the XML holds semicolons.)
# Runs lupdate over a scratch copy of each .ts file and compares it with the committed one,
# locations left out (a line moved is no new message); then checks that every message is
# finished and not empty, and that lrelease compiles all of them.
foreach(var LUPDATE LRELEASE TS_FILES SOURCES OPTIONS INCLUDE WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_ts_up_to_date.cmake: ${var} not given")
  endif()
endforeach()
string(REPLACE "|" ";" TS_FILES "${TS_FILES}")
string(REPLACE "|" ";" SOURCES "${SOURCES}")
string(REPLACE "|" ";" OPTIONS "${OPTIONS}")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# The messages of a .ts text without where they are: <location> elements and blank lines.
function(messages_only text out)
  string(REGEX REPLACE "[ \t]*<location[^>]*/>\r?\n" "" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

set(problems "")
foreach(ts IN LISTS TS_FILES)
  get_filename_component(name "${ts}" NAME)
  set(copy "${WORK_DIR}/${name}")
  file(COPY_FILE "${ts}" "${copy}")
  execute_process(COMMAND "${LUPDATE}" ${OPTIONS} -I "${INCLUDE}" ${SOURCES} -ts "${copy}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "lupdate failed on ${name} (${rc}):\n${out}\n${err}")
  endif()
  file(READ "${ts}" committed)
  file(READ "${copy}" fresh)
  messages_only("${committed}" committed_messages)
  messages_only("${fresh}" fresh_messages)
  if(NOT committed_messages STREQUAL fresh_messages)
    file(WRITE "${WORK_DIR}/${name}.committed" "${committed_messages}")
    file(WRITE "${WORK_DIR}/${name}.fresh" "${fresh_messages}")
    execute_process(COMMAND diff -u "${WORK_DIR}/${name}.committed" "${WORK_DIR}/${name}.fresh"
                    OUTPUT_VARIABLE diff)
    string(REGEX MATCH "Found [^\n]*" found "${out}")
    string(CONCAT problem
           "${name} is out of date with the sources (lupdate: ${found}); run "
           "`cmake --build build/release --target update_translations` and translate the new "
           "messages. What lupdate would change:\n${diff}")
    string(APPEND problems "${problem}\n\n")
  endif()

  string(REGEX MATCHALL "type=\"(unfinished|vanished|obsolete)\"" unfinished "${committed}")
  list(LENGTH unfinished n_unfinished)
  if(n_unfinished GREATER 0)
    string(APPEND problems "${name}: ${n_unfinished} unfinished, vanished or obsolete message(s)\n")
  endif()
  string(REGEX MATCHALL "<translation></translation>|<translation/>|<numerusform></numerusform>|<numerusform/>"
         empty "${committed}")
  list(LENGTH empty n_empty)
  if(n_empty GREATER 0)
    string(APPEND problems "${name}: ${n_empty} empty translation(s)\n")
  endif()
  string(REGEX MATCHALL "<message" all "${committed}")
  list(LENGTH all n_messages)

  execute_process(COMMAND "${LRELEASE}" "${ts}" -qm "${WORK_DIR}/${name}.qm"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REGEX MATCH "Generated ([0-9]+) translation\\(s\\) \\(([0-9]+) finished and ([0-9]+) unfinished\\)"
         generated "${out}")
  if(NOT rc EQUAL 0 OR NOT generated OR NOT CMAKE_MATCH_3 EQUAL 0
     OR NOT CMAKE_MATCH_2 EQUAL n_messages OR NOT err STREQUAL "")
    string(APPEND problems "${name}: lrelease (${rc}): ${out}${err}\n")
  endif()
  message(STATUS "${name}: ${n_messages} messages, lrelease: ${generated}")
endforeach()

if(NOT problems STREQUAL "")
  message(NOTICE "${problems}")  # as it is: FATAL_ERROR would re-wrap the diff
  message(FATAL_ERROR "the translations are not up to date with the sources")
endif()
