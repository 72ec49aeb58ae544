# plan_grid: CSV grid and ROS map inputs, both planners, invalid start, bad usage.
# The data files (examples/data/planning_hill.csv, planning_map.{yaml,pgm}) are small hand-made
# examples: a cost hill of height 10 at (5, 5), and a 40×30 map with a wall at x ≈ 5 with a gap.
set(_summary "summary solved=1 time_ms=[0-9.e+-]+ iterations=[0-9]+ nodes=[0-9]+ length=[0-9.e+-]+ mechanical_work=[0-9.e+-]+ integral_cost=[0-9.e+-]+ max_cost=[0-9.e+-]+")
add_test(NAME "cli: plan_grid plans over a CSV grid"
  COMMAND $<TARGET_FILE:plan_grid> --cost examples/data/planning_hill.csv --resolution 0.25 --origin 0 0
          --start 1 5 --goal 9 5 --seed 3
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("cli: plan_grid plans over a CSV grid" PROPERTIES PASS_REGULAR_EXPRESSION "^1 5\n.*9 5\n${_summary}")
add_test(NAME "cli: plan_grid --planner bitrrt plans over a ROS map"
  COMMAND $<TARGET_FILE:plan_grid> --map examples/data/planning_map.yaml --start 2 2 --goal 8 2 --planner bitrrt
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("cli: plan_grid --planner bitrrt plans over a ROS map" PROPERTIES PASS_REGULAR_EXPRESSION "${_summary}")
add_test(NAME "cli: plan_grid reports a start in an obstacle"
  COMMAND $<TARGET_FILE:plan_grid> --map examples/data/planning_map.yaml --start 5 1 --goal 8 2
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("cli: plan_grid reports a start in an obstacle" PROPERTIES
  PASS_REGULAR_EXPRESSION "summary solved=0 .*start_invalid: start is in an obstacle")
add_test(NAME "cli: plan_grid rejects bad arguments"
  COMMAND $<TARGET_FILE:plan_grid> --cost examples/data/planning_hill.csv --start 1 5 --goal 9 5)
set_tests_properties("cli: plan_grid rejects bad arguments" PROPERTIES
  PASS_REGULAR_EXPRESSION "--cost needs --resolution and --origin.*usage: plan_grid")
add_test(NAME "cli: plan_grid exits 1 when unsolved"
  COMMAND $<TARGET_FILE:plan_grid> --map examples/data/planning_map.yaml --start 2 2 --goal 8 2 --max-iterations 1
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("cli: plan_grid exits 1 when unsolved" PROPERTIES WILL_FAIL ON)
add_test(NAME "cli: plan_grid names a malformed map key"
  COMMAND $<TARGET_FILE:plan_grid> --map tests/cli/data/bad_resolution_map.yaml --start 2 2 --goal 8 2
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("cli: plan_grid names a malformed map key" PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_resolution_map.yaml: 'resolution' is not a finite number: '0.25m'")
add_test(NAME "cli: plan_grid refuses a negative seed"
  COMMAND $<TARGET_FILE:plan_grid> --map examples/data/planning_map.yaml --start 2 2 --goal 8 2 --seed -1
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("cli: plan_grid refuses a negative seed" PROPERTIES
  PASS_REGULAR_EXPRESSION "--seed: '-1' is not a non-negative integer")
