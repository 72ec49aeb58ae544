# access_control: after the default number of steps the learned greedy policy's exact average
# reward is within 2 % of the optimum, for several seeds. In script mode (cmake -P) this file is
# the checker: it runs the program and parses its output.
if(CMAKE_SCRIPT_MODE_FILE)
  execute_process(COMMAND "${PROGRAM}" --seed "${SEED}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "access_control failed (${rc}): ${err}")
  endif()
  string(REPEAT " [01]" 11 actions)  # CMake regexes have no {n}
  foreach(p 1 2 4 8)
    if(NOT out MATCHES "policy priority=${p}:${actions}\n")
      message(FATAL_ERROR "no policy line for priority ${p} in:\n${out}")
    endif()
  endforeach()
  foreach(key rho optimal_rho policy_rho)
    if(NOT out MATCHES "(^|\n)${key}=([0-9.eE+-]+)\n")
      message(FATAL_ERROR "no ${key}= line in:\n${out}")
    endif()
    set(${key} "${CMAKE_MATCH_2}")
  endforeach()
  # CMake has no floating-point comparison: compare in micro-units.
  math(EXPR ok "0")
  string(REGEX REPLACE "^([0-9]+)\\.([0-9]+)$" "\\1\\2" opt_micro "${optimal_rho}")
  string(REGEX REPLACE "^([0-9]+)\\.([0-9]+)$" "\\1\\2" pol_micro "${policy_rho}")
  math(EXPR opt_micro "${opt_micro}")
  math(EXPR pol_micro "${pol_micro}")
  math(EXPR lhs "${pol_micro} * 100")
  math(EXPR rhs "${opt_micro} * 98")
  if(lhs LESS rhs)
    message(FATAL_ERROR "policy_rho=${policy_rho} is not within 2 % of optimal_rho=${optimal_rho}")
  endif()
  message(STATUS "seed ${SEED}: policy_rho=${policy_rho} optimal_rho=${optimal_rho} rho=${rho}")
  return()
endif()

foreach(_seed 1 2 3 4 5)
  add_test(NAME "cli: access_control --seed ${_seed} is within 2 % of the optimum"
    COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:access_control> -DSEED=${_seed}
            -P "${CMAKE_CURRENT_LIST_FILE}")
endforeach()
include("${CMAKE_CURRENT_LIST_DIR}/scripts/check_function.cmake")  # proxemics_cli_check()
proxemics_cli_check(NAME "access_control rejects a bad option" PROGRAM access_control RC 2 ARGS "--steps|-3"
                    STDOUT "^$" STDERR "^access_control: --steps: '-3' is not a non-negative integer\nusage: ")
proxemics_cli_check(NAME "access_control rejects a bad alpha" PROGRAM access_control RC 2 ARGS "--alpha|0"
                    STDOUT "^$" STDERR [=[^access_control: --alpha: '0' is out of range \(0, 1\]]=])
