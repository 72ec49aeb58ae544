# visit_order: the output format, a hand-checked instance, GA = exact on a small room, and errors.
# In script mode (cmake -P) this file is the checker.
if(CMAKE_SCRIPT_MODE_FILE)
  execute_process(COMMAND "${PROGRAM}" ${ARGS} INPUT_FILE "${INPUT}" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "visit_order failed (${rc}): ${err}")
  endif()
  set(num "[0-9]+\\.[0-9]+")
  if(NOT out MATCHES "^ga order=([0-9 ]+) cost=(${num})\nexact order=([0-9 ]+) cost=(${num})\n$")
    message(FATAL_ERROR "unexpected output:\n${out}")
  endif()
  set(ga_cost "${CMAKE_MATCH_2}")
  set(exact_order "${CMAKE_MATCH_3}")
  set(exact_cost "${CMAKE_MATCH_4}")
  if(DEFINED EXPECT_ORDER AND NOT exact_order STREQUAL "${EXPECT_ORDER}")
    message(FATAL_ERROR "exact order ${exact_order}, expected ${EXPECT_ORDER}")
  endif()
  if(DEFINED EXPECT_COST AND NOT exact_cost STREQUAL "${EXPECT_COST}")
    message(FATAL_ERROR "exact cost ${exact_cost}, expected ${EXPECT_COST}")
  endif()
  if(NOT ga_cost STREQUAL exact_cost)
    message(FATAL_ERROR "ga cost ${ga_cost} differs from the exact ${exact_cost}")
  endif()
  return()
endif()

set(_vo_data "${PROJECT_SOURCE_DIR}/tests/data")
add_test(NAME "cli: visit_order on a line"
  COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:visit_order> -DINPUT=${_vo_data}/visit_order_line.txt
          "-DEXPECT_ORDER=2 3 1" -DEXPECT_COST=3.000000 -P "${CMAKE_CURRENT_LIST_FILE}")
add_test(NAME "cli: visit_order closed on a line"
  COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:visit_order> -DINPUT=${_vo_data}/visit_order_line.txt
          -DARGS=--closed -DEXPECT_COST=6.000000 -P "${CMAKE_CURRENT_LIST_FILE}")
add_test(NAME "cli: visit_order GA equals the exact order in a room of eight"
  COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:visit_order> -DINPUT=${_vo_data}/visit_order_ring.txt
          -P "${CMAKE_CURRENT_LIST_FILE}")
include("${CMAKE_CURRENT_LIST_DIR}/scripts/check_function.cmake")  # proxemics_cli_check()
file(WRITE "${PROJECT_BINARY_DIR}/tests/visit_order_malformed.txt" "0 0\n1 x\n")
proxemics_cli_check(NAME "visit_order rejects a malformed line" PROGRAM visit_order RC 1
                    INPUT "${PROJECT_BINARY_DIR}/tests/visit_order_malformed.txt" STDOUT "^$"
                    STDERR [=[^visit_order: stdin:2: expected "x y" \(two finite numbers\), got "1 x"]=])
proxemics_cli_check(NAME "visit_order rejects empty input" PROGRAM visit_order RC 1 INPUT /dev/null STDOUT "^$"
                    STDERR "^visit_order: no input: expected the robot's start")
proxemics_cli_check(NAME "visit_order rejects a bad option" PROGRAM visit_order RC 2 ARGS "--population|1"
                    STDERR [=[^visit_order: --population: '1' is out of range \[2, 10000\]]=])
