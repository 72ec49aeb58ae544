# Runs PROGRAM with BASE, then with BASE and each variant in turn, and requires every run to
# succeed and each variant's result (standard output, or RESULT) to differ from the base's: every
# option is used (cmake -P script).
#   PROGRAM   the program
#   BASE      the arguments of every run, separated by '|'
#   VARIANTS  the options each variant adds, separated by ';', their words by '|'
#   DROP      optional regular expression removed from the outputs first (a time, say)
#   RESULT    optional file the program writes, compared instead of standard output
#   REMOVE    optional file removed before each run (a memory the program would resume from)
string(REPLACE "|" ";" _base "${BASE}")
function(_run_once out_var)
  if(DEFINED REMOVE)
    file(REMOVE "${REMOVE}")
  endif()
  execute_process(COMMAND "${PROGRAM}" ${_base} ${ARGN} RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "'${ARGN}' failed (${_rc}): ${_err}")
  endif()
  if(DEFINED RESULT)
    file(READ "${RESULT}" _out)
  endif()
  if(DEFINED DROP)
    string(REGEX REPLACE "${DROP}" "" _out "${_out}")
  endif()
  set(${out_var} "${_out}" PARENT_SCOPE)
endfunction()
_run_once(_reference)
foreach(_variant IN LISTS VARIANTS)
  string(REPLACE "|" ";" _words "${_variant}")
  _run_once(_out ${_words})
  if(_out STREQUAL _reference)
    message(FATAL_ERROR "'${_variant}' does not change the output:\n${_out}")
  endif()
  message(STATUS "'${_variant}' changes the output")
endforeach()
