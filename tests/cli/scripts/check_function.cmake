# proxemics_cli_check(NAME <test> PROGRAM <target> RC <status> [ARGS a|b|c] [INPUT file]
#   [STDOUT_FILE file] [STDOUT regex] [STDERR regex] [VARIANT_FROM text VARIANT_TO text]
#   [LINK file LINK_TO target] [WORKING_DIRECTORY dir])
# One CLI test run by scripts/check.cmake: the exit status must be RC exactly (CTest's
# PASS_REGULAR_EXPRESSION and WILL_FAIL would ignore it or take any failure) and stdout/stderr
# must match their regexes; anchor those to the case (the option's or file's own message, "^prog:
# --opt: ..."), not to text the usage also prints. With VARIANT_FROM, the test first writes a copy
# of examples/scenarios/people3.json with one substitution, and the string @VARIANT@ in ARGS
# names it.
include_guard(GLOBAL)
set(_proxemics_cli_check_script "${CMAKE_CURRENT_LIST_DIR}/check.cmake")
set(_proxemics_cli_variants "${PROJECT_BINARY_DIR}/tests/cli_variants")
file(MAKE_DIRECTORY "${_proxemics_cli_variants}")
function(proxemics_cli_check)
  cmake_parse_arguments(C "" "NAME;PROGRAM;RC;ARGS;INPUT;STDOUT_FILE;STDOUT;STDERR;VARIANT_FROM;VARIANT_TO;LINK;LINK_TO;WORKING_DIRECTORY" "" ${ARGN})
  if(NOT DEFINED C_RC)
    message(FATAL_ERROR "proxemics_cli_check(${C_NAME}): RC is required")
  endif()
  set(_defs "-DPROGRAM=$<TARGET_FILE:${C_PROGRAM}>" "-DEXPECT_RC=${C_RC}")
  if(DEFINED C_VARIANT_FROM)
    string(MAKE_C_IDENTIFIER "${C_NAME}" _id)
    set(_variant "${_proxemics_cli_variants}/${_id}.json")
    string(REPLACE "@VARIANT@" "${_variant}" C_ARGS "${C_ARGS}")
    list(APPEND _defs "-DVARIANT=${_variant}" "-DVARIANT_OF=${PROJECT_SOURCE_DIR}/examples/scenarios/people3.json"
         "-DVARIANT_FROM=${C_VARIANT_FROM}" "-DVARIANT_TO=${C_VARIANT_TO}")
  endif()
  foreach(_k ARGS INPUT STDOUT_FILE LINK LINK_TO)
    if(DEFINED C_${_k})
      list(APPEND _defs "-D${_k}=${C_${_k}}")
    endif()
  endforeach()
  if(DEFINED C_STDOUT)
    list(APPEND _defs "-DEXPECT_STDOUT=${C_STDOUT}")
  endif()
  if(DEFINED C_STDERR)
    list(APPEND _defs "-DEXPECT_STDERR=${C_STDERR}")
  endif()
  set(_wd "")
  if(DEFINED C_WORKING_DIRECTORY)
    set(_wd WORKING_DIRECTORY "${C_WORKING_DIRECTORY}")
  endif()
  add_test(NAME "cli: ${C_NAME}" COMMAND "${CMAKE_COMMAND}" ${_defs} -P "${_proxemics_cli_check_script}" ${_wd})
endfunction()
