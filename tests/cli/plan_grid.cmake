# plan_grid: CSV grid and ROS map inputs, both planners, queries from stdin, and one test per
# class of bad input. examples/data/planning_hill.csv and planning_map.{yaml,pgm} are small
# hand-made examples: a cost hill of height 10 at (5, 5), and a 40×30 map with a wall at x ≈ 5
# with a gap. tests/cli/data/plan_grid_* are the bad inputs (and a closed wall on a 1 m grid).
set(_summary "summary solved=1 time_ms=[0-9.e+-]+ iterations=[0-9]+ nodes=[0-9]+ goal_distance=[0-9.e+-]+ length=[0-9.e+-]+ mechanical_work=[0-9.e+-]+ integral_cost=[0-9.e+-]+ max_cost=[0-9.e+-]+")
set(_map examples/data/planning_map.yaml)
set(_data tests/cli/data)

# Runs plan_grid with `args`, passes if the output (stdout and stderr) matches `regex`.
function(proxemics_plan_grid_test name regex)
  add_test(NAME "cli: plan_grid ${name}" COMMAND $<TARGET_FILE:plan_grid> ${ARGN}
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties("cli: plan_grid ${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
# The same through sh (for redirections); the exit status is printed last as "exit=N".
function(proxemics_plan_grid_shell_test name regex script)
  add_test(NAME "cli: plan_grid ${name}" COMMAND sh -c "${script}; echo exit=$?" plan_grid $<TARGET_FILE:plan_grid>
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties("cli: plan_grid ${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()

proxemics_plan_grid_test("plans over a CSV grid" "^1 5\n.*9 5\n${_summary}\n$"
  --cost examples/data/planning_hill.csv --resolution 0.25 --origin 0 0 --start 1 5 --goal 9 5 --seed 3)
proxemics_plan_grid_test("--planner bitrrt plans over a ROS map" "${_summary}"
  --map ${_map} --start 2 2 --goal 8 2 --planner bitrrt)
proxemics_plan_grid_test("reports a start in an obstacle" "summary solved=0 .*start_invalid: start is in an obstacle"
  --map ${_map} --start 5 1 --goal 8 2)
proxemics_plan_grid_test("rejects bad arguments" "--cost: needs --resolution and --origin\nusage: plan_grid"
  --cost examples/data/planning_hill.csv --start 1 5 --goal 9 5)
add_test(NAME "cli: plan_grid exits 1 when unsolved"
  COMMAND $<TARGET_FILE:plan_grid> --map ${_map} --start 2 2 --goal 8 2 --max-iterations 1
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("cli: plan_grid exits 1 when unsolved" PROPERTIES WILL_FAIL ON)
proxemics_plan_grid_test("--help prints the options" "^usage: plan_grid .*--queries FILE.*--help"
  --help)
proxemics_plan_grid_test("names a malformed map key"
  "bad_resolution_map.yaml: line 2, resolution: must be a finite number > 0, got '0.25m'"
  --map ${_data}/bad_resolution_map.yaml --start 2 2 --goal 8 2)
proxemics_plan_grid_test("refuses a negative seed" "--seed: '-1' is not a non-negative integer"
  --map ${_map} --start 2 2 --goal 8 2 --seed -1)
proxemics_plan_grid_test("caps the iteration budget" "--max-iterations: '100000001' is out of range \\[1, 100000000\\]"
  --map ${_map} --start 2 2 --goal 8 2 --max-iterations 100000001)
proxemics_plan_grid_test("names a non-positive step" "--step: '0' is not > 0"
  --map ${_map} --start 2 2 --goal 8 2 --step 0)

# The goal tolerance is in metres whatever the resolution: on a 1 m grid a closed wall is not
# "solved" from its near side (a five-cell default tolerance was 5 m).
proxemics_plan_grid_test("does not reach across a wall on a 1 m grid" "summary solved=0 .* goal_distance=nan"
  --map ${_data}/plan_grid_wall_1m.yaml --start 4.5 2.5 --goal 7.5 2.5 --max-iterations 3000)

# Map readers: sizes before allocation, pixels against maxval, duplicate keys, thresholds, yaw.
proxemics_plan_grid_test("refuses a huge PGM before allocating"
  "plan_grid_huge.pgm: line 2, size: 100000 x 100000 pixels exceeds the limit of 25000000 cells"
  --map ${_data}/plan_grid_huge.yaml --start 1 1 --goal 2 2)
proxemics_plan_grid_test("checks pixels against maxval"
  "plan_grid_above_maxval.pgm: line 5, pixel \\(row 1, column 1\\): must be an integer from 0 to maxval 200, got '255'"
  --map ${_data}/plan_grid_above_maxval.yaml --start 0.1 0.1 --goal 0.6 0.4)
proxemics_plan_grid_test("rejects a duplicate map key" "plan_grid_duplicate_key.yaml: line 3, resolution: given twice"
  --map ${_data}/plan_grid_duplicate_key.yaml --start 2 2 --goal 8 2)
proxemics_plan_grid_test("checks the map thresholds"
  "plan_grid_thresholds.yaml: line 5, free_thresh: must be below occupied_thresh, got free_thresh 0.500000 and occupied_thresh 0.300000"
  --map ${_data}/plan_grid_thresholds.yaml --start 2 2 --goal 8 2)
proxemics_plan_grid_test("refuses a rotated map" "plan_grid_yaw.yaml: origin: a yaw of 0.500000 rad is not supported"
  --map ${_data}/plan_grid_yaw.yaml --start 2 2 --goal 8 2)
proxemics_plan_grid_test("names the CSV file and line" "plan_grid_ragged.csv: line 2: has 2 values, the first row 3"
  --cost ${_data}/plan_grid_ragged.csv --resolution 1 --origin 0 0 --start 0.5 0.5 --goal 1.5 0.5)

# The option kinds of examples/common/cli.hpp: a point (two numbers, each checked, both needed), a
# choice, a file name (not empty).
proxemics_plan_grid_test("names the bad half of a point" "--start: 'x' is not a finite number\nusage: plan_grid"
  --map ${_map} --start 2 x --goal 8 2)
proxemics_plan_grid_test("needs both numbers of a point" "--goal: needs a value\nusage: plan_grid"
  --map ${_map} --start 2 2 --goal 8)
proxemics_plan_grid_test("names a bad choice" "--planner: must be trrt or bitrrt, got 'rrt'"
  --map ${_map} --start 2 2 --goal 8 2 --planner rrt)
proxemics_plan_grid_shell_test("refuses an empty file name" "--out: needs a file name, got ''\n.*exit=2"
  "\"$1\" --map ${_map} --start 2 2 --goal 8 2 --out ''")

# Many queries on one map from stdin or a file; a malformed line names its file and line.
proxemics_plan_grid_shell_test("answers queries from stdin" "^${_summary}\n${_summary}\nexit=0\n$"
  "\"$1\" --map ${_map} --queries - --no-path < ${_data}/plan_grid_queries.txt")
proxemics_plan_grid_test("answers queries from a file" "^${_summary}\n${_summary}\n$"
  --map ${_map} --queries ${_data}/plan_grid_queries.txt --no-path)
proxemics_plan_grid_test("names a malformed line of a queries file"
  "plan_grid_bad_query.txt:2: a query is 'XS YS XG YG' \\(four finite numbers\\), got '2 2 8'"
  --map ${_map} --queries ${_data}/plan_grid_bad_query.txt --no-path)
proxemics_plan_grid_shell_test("names a malformed query line"
  "stdin:2: a query is 'XS YS XG YG' \\(four finite numbers\\), got '2 2 8'\nexit=2"
  "\"$1\" --map ${_map} --queries - --no-path < ${_data}/plan_grid_bad_query.txt")
# Every write is checked: a full device fails the run with a message.
proxemics_plan_grid_shell_test("fails on a full stdout" "plan_grid: cannot write standard output: No space left on device\nexit=2"
  "\"$1\" --map ${_map} --start 2 2 --goal 8 2 > /dev/full")
proxemics_plan_grid_shell_test("fails on a full --out file" "plan_grid: cannot write /dev/full: No space left on device\nexit=2"
  "\"$1\" --map ${_map} --start 2 2 --goal 8 2 --out /dev/full")
# Every planning option changes the path or its summary (--max-time binds only on a slow run, and
# --max-iterations is the unsolved case above).
add_test(NAME "cli: plan_grid every planning option changes the result"
  COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:plan_grid> "-DBASE=--map|${_map}|--start|2|2|--goal|8|2"
          "-DVARIANTS=--seed|5;--step|0.3;--goal-tolerance|0.2;--planner|bitrrt" "-DDROP=time_ms=[^ ]+"
          -P "${CMAKE_CURRENT_LIST_DIR}/scripts/options_change.cmake"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
