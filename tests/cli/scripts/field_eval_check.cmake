# Runs one field_eval command and checks its exit code, output and files (cmake -P script).
#   PROGRAM        the program
#   ARGS           its arguments, separated by '|'
#   INPUT          optional file fed to stdin
#   EXPECT_RC      expected exit code
#   EXPECT_STDOUT  optional regular expression stdout must match
#   EXPECT_STDERR  optional regular expression stderr must match
#   EXPECT_FILES   optional files (separated by '|') that must exist afterwards; removed first
string(REPLACE "|" ";" _args "${ARGS}")
string(REPLACE "|" ";" _files "${EXPECT_FILES}")
foreach(_f IN LISTS _files)
  file(REMOVE "${_f}")
endforeach()
set(_input "")
if(INPUT)
  set(_input INPUT_FILE "${INPUT}")
endif()
execute_process(COMMAND "${PROGRAM}" ${_args} ${_input}
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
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
