# Runs PROGRAM with BASE (and REFERENCE), twice, then with BASE and each variant in turn, and
# requires every run to succeed, the two reference runs to agree (so a difference is the
# option's, not noise) and each variant's result (standard output, or RESULT) to differ from the
# reference's: every option is used (cmake -P script).
#   PROGRAM    the program
#   BASE       the arguments of every run, separated by '|'
#   REFERENCE  optional arguments of the reference run only (a variant then replaces them)
#   VARIANTS   the options each variant adds, separated by ';', their words by '|'
#   DROP       optional regular expression removed from the results first: what differs for
#              another reason than the result (a time; an option the result only records)
#   RESULT     optional file the program writes, compared instead of standard output
#   REMOVE     optional file removed before each run (a memory the program would resume from)
string(REPLACE "|" ";" _base "${BASE}")
string(REPLACE "|" ";" _reference_args "${REFERENCE}")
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
_run_once(_reference ${_reference_args})
_run_once(_again ${_reference_args})
if(NOT _again STREQUAL _reference)
  message(FATAL_ERROR "two runs with the same options differ:\n${_reference}\n----\n${_again}")
endif()
foreach(_variant IN LISTS VARIANTS)
  string(REPLACE "|" ";" _words "${_variant}")
  _run_once(_out ${_words})
  if(_out STREQUAL _reference)
    message(FATAL_ERROR "'${_variant}' does not change the output:\n${_out}")
  endif()
  message(STATUS "'${_variant}' changes the output")
endforeach()
