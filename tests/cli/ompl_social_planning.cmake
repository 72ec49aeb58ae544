# The OMPL example plans through the adapter and reports a solved, scored path; its options are
# checked by examples/common/cli.hpp (exit status 2, the option named). The budgets are
# iterations: a wall-clock budget would let the machine's load decide the test.
if(PROXEMICS_HAVE_OMPL)
  include("${CMAKE_CURRENT_LIST_DIR}/scripts/check_function.cmake")  # proxemics_cli_check()
  set(_osp_summary "summary solved=%d planner=trrt time_ms=[0-9.]+ length=[0-9.]+ mechanical_work=[0-9.]+ integral_cost=[0-9.]+ max_cost=[0-9.]+\n$")
  string(REPLACE "%d" "1" _osp_solved "${_osp_summary}")
  string(REPLACE "%d" "0" _osp_unsolved "${_osp_summary}")
  proxemics_cli_check(NAME "ompl_social_planning solves with OMPL TRRT" PROGRAM ompl_social_planning RC 0
                      ARGS "--planner|trrt|--seed|3|--time|86400|--max-iterations|100000"
                      STDOUT "^0.5000 0.5000\n.*\n${_osp_solved}")
  # Exit status 1 exactly when unsolved; the iteration budget is used.
  proxemics_cli_check(NAME "ompl_social_planning exits 1 when its iteration budget runs out"
                      PROGRAM ompl_social_planning RC 1
                      ARGS "--planner|trrt|--seed|3|--time|86400|--max-iterations|1" STDOUT "${_osp_unsolved}")
  proxemics_cli_check(NAME "ompl_social_planning rejects an unknown planner" PROGRAM ompl_social_planning RC 2
                      ARGS "--planner|astar" STDOUT "^$"
                      STDERR "^ompl_social_planning: --planner: must be trrt, bitrrt or rrtstar, got 'astar'\nusage: ")
  proxemics_cli_check(NAME "ompl_social_planning rejects a zero time budget" PROGRAM ompl_social_planning RC 2
                      ARGS "--time|0" STDOUT "^$"
                      STDERR [=[^ompl_social_planning: --time: '0' is out of range \(0, 86400\]]=])
  proxemics_cli_check(NAME "ompl_social_planning rejects a zero iteration budget" PROGRAM ompl_social_planning RC 2
                      ARGS "--max-iterations|0" STDOUT "^$"
                      STDERR [=[^ompl_social_planning: --max-iterations: '0' is out of range \[1, 100000000\]]=])
endif()
