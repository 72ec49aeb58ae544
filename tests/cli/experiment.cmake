# The experiment's programs on short runs: they print the paper's numbers beside ours and reject
# bad arguments and bad scenario files.
add_test(NAME "cli: table2 short run"
  COMMAND $<TARGET_FILE:table2> --seeds 2 --iterations 300 --scenario "${PROJECT_SOURCE_DIR}/examples/scenarios/people3.json")
set_tests_properties("cli: table2 short run" PROPERTIES PASS_REGULAR_EXPRESSION "paper \\(its own units\\).*learned \\(band reading\\).*converged")
add_test(NAME "cli: table3 rejects an unknown flag" COMMAND $<TARGET_FILE:table3> --sedes 3)
set_tests_properties("cli: table3 rejects an unknown flag" PROPERTIES WILL_FAIL ON)
add_test(NAME "cli: table2 rejects a missing scenario" COMMAND $<TARGET_FILE:table2> --scenario /nonexistent.json)
set_tests_properties("cli: table2 rejects a missing scenario" PROPERTIES WILL_FAIL ON)
add_test(NAME "cli: robot_study converges for the five subjects" COMMAND $<TARGET_FILE:robot_study>)
set_tests_properties("cli: robot_study converges for the five subjects" PROPERTIES PASS_REGULAR_EXPRESSION "5 of 5 subjects")
