# plan_grid: CSV grid and ROS map inputs, both planners, queries from stdin, and one test per
# class of bad input. examples/data/planning_hill.csv and planning_map.{yaml,pgm} are small
# hand-made examples: a cost hill of height 10 at (5, 5), and a 40×30 map with a wall at x ≈ 5
# with a gap. tests/cli/data/plan_grid_* are the bad inputs (and a closed wall on a 1 m grid).
set(_summary "summary solved=1 time_ms=[0-9.e+-]+ iterations=[0-9]+ nodes=[0-9]+ goal_distance=[0-9.e+-]+ length=[0-9.e+-]+ mechanical_work=[0-9.e+-]+ integral_cost=[0-9.e+-]+ max_cost=[0-9.e+-]+")
set(_map examples/data/planning_map.yaml)
set(_data tests/cli/data)

include("${CMAKE_CURRENT_LIST_DIR}/scripts/check_function.cmake")  # proxemics_cli_check()
# Runs plan_grid with `args` in the source tree: the exit status must be `rc` (0 every query
# solved, 1 one was not, 2 a bad command line, a bad input or a failed write), stdout must match
# `out` and stderr `err` ("" matches anything).
# `INPUT file` and `STDOUT_FILE file` among the arguments feed stdin and take stdout.
function(proxemics_plan_grid_test name rc out err)
  cmake_parse_arguments(G "" "INPUT;STDOUT_FILE" "" ${ARGN})
  list(JOIN G_UNPARSED_ARGUMENTS "|" _args)
  set(_streams "")
  foreach(_k INPUT STDOUT_FILE)
    if(DEFINED G_${_k})
      list(APPEND _streams ${_k} "${G_${_k}}")
    endif()
  endforeach()
  if(NOT out STREQUAL "")
    list(APPEND _streams STDOUT "${out}")
  endif()
  if(NOT err STREQUAL "")
    list(APPEND _streams STDERR "${err}")
  endif()
  proxemics_cli_check(NAME "plan_grid ${name}" PROGRAM plan_grid RC ${rc} ARGS "${_args}" ${_streams}
                      WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
endfunction()
# The same through sh (for redirections); the exit status is printed last as "exit=N".
function(proxemics_plan_grid_shell_test name regex script)
  add_test(NAME "cli: plan_grid ${name}" COMMAND sh -c "${script}; echo exit=$?" plan_grid $<TARGET_FILE:plan_grid>
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties("cli: plan_grid ${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
set(_usage "\nusage: plan_grid ")

proxemics_plan_grid_test("plans over a CSV grid" 0 "^1 5\n.*9 5\n${_summary}\n$" "^$"
  --cost examples/data/planning_hill.csv --resolution 0.25 --origin 0 0 --start 1 5 --goal 9 5 --seed 3)
proxemics_plan_grid_test("--planner bitrrt plans over a ROS map" 0 "\n${_summary}\n$" "^$"
  --map ${_map} --start 2 2 --goal 8 2 --planner bitrrt)
proxemics_plan_grid_test("reports a start in an obstacle" 1 "^summary solved=0 "
  "^plan_grid: start_invalid: start is in an obstacle"
  --map ${_map} --start 5 1 --goal 8 2)
proxemics_plan_grid_test("rejects bad arguments" 2 "^$" "^plan_grid: --cost: needs --resolution and --origin${_usage}"
  --cost examples/data/planning_hill.csv --start 1 5 --goal 9 5)
# Exit status 1 exactly: a bad command line (2) or a crash must not pass for "unsolved".
proxemics_plan_grid_test("exits 1 when unsolved" 1 "^summary solved=0 [^\n]* iterations=1 "
  "^plan_grid: no_solution: iteration budget of 1 iterations exhausted\n$"
  --map ${_map} --start 2 2 --goal 8 2 --max-iterations 1)
proxemics_plan_grid_test("--help prints the options" 0 "^usage: plan_grid .*--queries FILE.*--help" "^$"
  --help)
proxemics_plan_grid_test("names a malformed map key" 2 "^$"
  "^plan_grid: [^\n]*bad_resolution_map.yaml: line 2, resolution: must be a finite number > 0, got '0.25m'\n$"
  --map ${_data}/bad_resolution_map.yaml --start 2 2 --goal 8 2)
proxemics_plan_grid_test("refuses a negative seed" 2 "^$" "^plan_grid: --seed: '-1' is not a non-negative integer${_usage}"
  --map ${_map} --start 2 2 --goal 8 2 --seed -1)
proxemics_plan_grid_test("caps the iteration budget" 2 "^$"
  "^plan_grid: --max-iterations: '100000001' is out of range \\[1, 100000000\\]${_usage}"
  --map ${_map} --start 2 2 --goal 8 2 --max-iterations 100000001)
proxemics_plan_grid_test("names a non-positive step" 2 "^$" "^plan_grid: --step: '0' is not > 0${_usage}"
  --map ${_map} --start 2 2 --goal 8 2 --step 0)

# The goal tolerance is in metres whatever the resolution: on a 1 m grid a closed wall is not
# "solved" from its near side (a five-cell default tolerance was 5 m).
proxemics_plan_grid_test("does not reach across a wall on a 1 m grid" 1 "^summary solved=0 [^\n]* goal_distance=nan "
  "^plan_grid: no_solution: iteration budget of 3000 iterations exhausted\n$"
  --map ${_data}/plan_grid_wall_1m.yaml --start 4.5 2.5 --goal 7.5 2.5 --max-iterations 3000)

# Map readers: sizes before allocation, pixels against maxval, duplicate keys, thresholds, yaw.
proxemics_plan_grid_test("refuses a huge PGM before allocating" 2 "^$"
  "^plan_grid: [^\n]*plan_grid_huge.pgm: line 2, size: 100000 x 100000 pixels exceeds the limit of 25000000 cells"
  --map ${_data}/plan_grid_huge.yaml --start 1 1 --goal 2 2)
proxemics_plan_grid_test("checks pixels against maxval" 2 "^$"
  "^plan_grid: [^\n]*plan_grid_above_maxval.pgm: line 5, pixel \\(row 1, column 1\\): must be an integer from 0 to maxval 200, got '255'"
  --map ${_data}/plan_grid_above_maxval.yaml --start 0.1 0.1 --goal 0.6 0.4)
proxemics_plan_grid_test("rejects a duplicate map key" 2 "^$" "^plan_grid: [^\n]*plan_grid_duplicate_key.yaml: line 3, resolution: given twice"
  --map ${_data}/plan_grid_duplicate_key.yaml --start 2 2 --goal 8 2)
proxemics_plan_grid_test("checks the map thresholds" 2 "^$"
  "^plan_grid: [^\n]*plan_grid_thresholds.yaml: line 5, free_thresh: must be below occupied_thresh, got free_thresh 0.500000 and occupied_thresh 0.300000"
  --map ${_data}/plan_grid_thresholds.yaml --start 2 2 --goal 8 2)
proxemics_plan_grid_test("refuses a rotated map" 2 "^$" "^plan_grid: [^\n]*plan_grid_yaw.yaml: origin: a yaw of 0.500000 rad is not supported"
  --map ${_data}/plan_grid_yaw.yaml --start 2 2 --goal 8 2)
proxemics_plan_grid_test("names the CSV file and line" 2 "^$" "^plan_grid: [^\n]*plan_grid_ragged.csv: line 2: has 2 values, the first row 3"
  --cost ${_data}/plan_grid_ragged.csv --resolution 1 --origin 0 0 --start 0.5 0.5 --goal 1.5 0.5)

# The option kinds of examples/common/cli.hpp: a point (two numbers, each checked, both needed), a
# choice, a file name (not empty).
proxemics_plan_grid_test("names the bad half of a point" 2 "^$" "^plan_grid: --start: 'x' is not a finite number${_usage}"
  --map ${_map} --start 2 x --goal 8 2)
proxemics_plan_grid_test("needs both numbers of a point" 2 "^$" "^plan_grid: --goal: needs a value${_usage}"
  --map ${_map} --start 2 2 --goal 8)
proxemics_plan_grid_test("names a bad choice" 2 "^$" "^plan_grid: --planner: must be trrt or bitrrt, got 'rrt'${_usage}"
  --map ${_map} --start 2 2 --goal 8 2 --planner rrt)
# (through sh: an empty argument does not survive the '|'-separated ARGS of the other tests)
proxemics_plan_grid_shell_test("refuses an empty file name" "^plan_grid: --out: needs a file name, got ''${_usage}.*\nexit=2\n$"
  "\"$1\" --map ${_map} --start 2 2 --goal 8 2 --out ''")

# Many queries on one map from stdin or a file; a malformed line names its file and line.
proxemics_plan_grid_test("answers queries from stdin" 0 "^${_summary}\n${_summary}\n$" "^$"
  --map ${_map} --queries - --no-path INPUT ${_data}/plan_grid_queries.txt)
proxemics_plan_grid_test("answers queries from a file" 0 "^${_summary}\n${_summary}\n$" "^$"
  --map ${_map} --queries ${_data}/plan_grid_queries.txt --no-path)
proxemics_plan_grid_test("names a malformed line of a queries file" 2 "^${_summary}\n$"
  "^plan_grid: [^\n]*plan_grid_bad_query.txt:2: a query is 'XS YS XG YG' \\(four finite numbers\\), got '2 2 8'"
  --map ${_map} --queries ${_data}/plan_grid_bad_query.txt --no-path)
proxemics_plan_grid_test("names a malformed query line" 2 "^${_summary}\n$"
  "^plan_grid: stdin:2: a query is 'XS YS XG YG' \\(four finite numbers\\), got '2 2 8'\n$"
  --map ${_map} --queries - --no-path INPUT ${_data}/plan_grid_bad_query.txt)
# Every write is checked: a full device fails the run with a message (exit status 2).
proxemics_plan_grid_test("fails on a full stdout" 2 "" "^plan_grid: cannot write standard output: No space left on device\n$"
  --map ${_map} --start 2 2 --goal 8 2 STDOUT_FILE /dev/full)
proxemics_plan_grid_test("fails on a full --out file" 2 "^$" "^plan_grid: cannot write /dev/full: No space left on device\n$"
  --map ${_map} --start 2 2 --goal 8 2 --out /dev/full)
# Every planning option changes the path or its summary (--max-time binds only on a slow run, and
# --max-iterations is the unsolved case above).
add_test(NAME "cli: plan_grid every planning option changes the result"
  COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:plan_grid> "-DBASE=--map|${_map}|--start|2|2|--goal|8|2"
          "-DVARIANTS=--seed|5;--step|0.3;--goal-tolerance|0.2;--planner|bitrrt" "-DDROP=time_ms=[^ ]+"
          -P "${CMAKE_CURRENT_LIST_DIR}/scripts/options_change.cmake"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
