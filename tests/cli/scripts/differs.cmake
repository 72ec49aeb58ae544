# Runs a program twice, on a scenario and on a copy with one value changed, and requires both runs
# to succeed with different standard output: the value is used (cmake -P script).
#   PROGRAM    the program
#   ARGS       arguments before the scenario, separated by '|'
#   SCENARIO   the scenario file; VARIANT the copy to write, with FROM replaced by TO
include("${CMAKE_CURRENT_LIST_DIR}/variant.cmake")
proxemics_write_variant("${SCENARIO}" "${FROM}" "${TO}" "${VARIANT}")
string(REPLACE "|" ";" _args "${ARGS}")
foreach(_run a b)
  if(_run STREQUAL "a")
    set(_file "${SCENARIO}")
  else()
    set(_file "${VARIANT}")
  endif()
  execute_process(COMMAND "${PROGRAM}" ${_args} "${_file}" RESULT_VARIABLE _rc OUTPUT_VARIABLE _out_${_run}
                  ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "${PROGRAM} ${_args} ${_file} failed (${_rc}): ${_err}")
  endif()
  # The run time printed in the header differs from run to run.
  string(REGEX REPLACE "[0-9.]+ s\\)" "s)" _out_${_run} "${_out_${_run}}")
endforeach()
message("with ${FROM}:\n${_out_a}\nwith ${TO}:\n${_out_b}")
if(_out_a STREQUAL _out_b)
  message(FATAL_ERROR "the output is the same with '${FROM}' and '${TO}': the value is not used")
endif()
