# Runs one program and checks its exit code, output and files (cmake -P script).
#   PROGRAM        the program
#   ARGS           its arguments, separated by '|'
#   INPUT          optional file fed to stdin
#   STDOUT_FILE    optional file stdout goes to (e.g. /dev/full); EXPECT_STDOUT is then unused
#   EXPECT_RC      expected exit code
#   EXPECT_STDOUT  optional regular expression stdout must match
#   EXPECT_STDERR  optional regular expression stderr must match
#   EXPECT_FILES   optional files (separated by '|') that must exist afterwards; removed first
#   VARIANT, VARIANT_OF, VARIANT_FROM, VARIANT_TO
#                  optional: first write VARIANT, a copy of VARIANT_OF with the text VARIANT_FROM
#                  replaced by VARIANT_TO (which must occur)
#   LINK, LINK_TO  optional: first make LINK a symbolic link to LINK_TO (an output that fails)
if(DEFINED VARIANT)
  include("${CMAKE_CURRENT_LIST_DIR}/variant.cmake")
  proxemics_write_variant("${VARIANT_OF}" "${VARIANT_FROM}" "${VARIANT_TO}" "${VARIANT}")
endif()
if(DEFINED LINK)
  file(REMOVE "${LINK}")
  file(CREATE_LINK "${LINK_TO}" "${LINK}" SYMBOLIC)
endif()
string(REPLACE "|" ";" _args "${ARGS}")
string(REPLACE "|" ";" _files "${EXPECT_FILES}")
foreach(_f IN LISTS _files)
  file(REMOVE "${_f}")
endforeach()
set(_input "")
if(INPUT)
  set(_input INPUT_FILE "${INPUT}")
endif()
set(_output OUTPUT_VARIABLE _out)
if(STDOUT_FILE)
  set(_output OUTPUT_FILE "${STDOUT_FILE}")
endif()
execute_process(COMMAND "${PROGRAM}" ${_args} ${_input}
  RESULT_VARIABLE _rc ${_output} ERROR_VARIABLE _err)
if(DEFINED LINK)
  file(REMOVE "${LINK}")
endif()
message("stdout:\n${_out}\nstderr:\n${_err}")
if(NOT "${_rc}" STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "exit code ${_rc}, expected ${EXPECT_RC}")
endif()
if(DEFINED EXPECT_STDOUT AND NOT _out MATCHES "${EXPECT_STDOUT}")
  message(FATAL_ERROR "stdout does not match: ${EXPECT_STDOUT}")
endif()
if(DEFINED EXPECT_STDERR AND NOT _err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match: ${EXPECT_STDERR}")
endif()
foreach(_f IN LISTS _files)
  if(NOT EXISTS "${_f}")
    message(FATAL_ERROR "missing output file ${_f}")
  endif()
endforeach()
