# The experiment's programs on short runs: they print the paper's numbers beside ours and reject
# bad arguments and bad scenario files.
add_test(NAME "cli: table2 short run"
  COMMAND $<TARGET_FILE:table2> --seeds 2 --iterations 300 --scenario "${PROJECT_SOURCE_DIR}/examples/scenarios/people3.json")
set_tests_properties("cli: table2 short run" PROPERTIES PASS_REGULAR_EXPRESSION
  "paper \\(its own units\\).*learned, personal memory.*learned, one shared model.*holds: +personal: every person at a best state")
add_test(NAME "cli: table3 rejects an unknown flag" COMMAND $<TARGET_FILE:table3> --sedes 3)
set_tests_properties("cli: table3 rejects an unknown flag" PROPERTIES WILL_FAIL ON)
add_test(NAME "cli: table2 rejects a missing scenario" COMMAND $<TARGET_FILE:table2> --scenario /nonexistent.json)
set_tests_properties("cli: table2 rejects a missing scenario" PROPERTIES WILL_FAIL ON)
add_test(NAME "cli: robot_study converges for the five subjects" COMMAND $<TARGET_FILE:robot_study>)
set_tests_properties("cli: robot_study converges for the five subjects" PROPERTIES PASS_REGULAR_EXPRESSION "5 of 5 subjects")
# The band reward peaks at the ground truth of the paper's scenario (Eq. 11, docs/reproduction.md), among all 165
# strictly ordered means states.
add_test(NAME "cli: reward_landscape ranks the ground truth first"
  COMMAND $<TARGET_FILE:reward_landscape> "${PROJECT_SOURCE_DIR}/examples/scenarios/people3.json" --strict --top 2)
set_tests_properties("cli: reward_landscape ranks the ground truth first" PROPERTIES PASS_REGULAR_EXPRESSION "rank 1 of 165")
add_test(NAME "cli: reward_landscape rejects a missing scenario" COMMAND $<TARGET_FILE:reward_landscape>)
set_tests_properties("cli: reward_landscape rejects a missing scenario" PROPERTIES WILL_FAIL ON)

# Personal proxemics on random casts (docs/reproduction.md): a short run must end with every
# person of both casts at a best state (deterministic answers), and the options must be checked.
add_test(NAME "cli: personal_casts learns two random casts"
  COMMAND $<TARGET_FILE:personal_casts> --casts 2 --seeds 3 --tours 200)
set_tests_properties("cli: personal_casts learns two random casts" PROPERTIES
  PASS_REGULAR_EXPRESSION "mean all-best fraction 1.000, worst 1.00")
add_test(NAME "cli: personal_casts with noisy yes/no answers"
  COMMAND $<TARGET_FILE:personal_casts> --casts 1 --seeds 3 --tours 200 --answer yes-no --flip 0.1)
set_tests_properties("cli: personal_casts with noisy yes/no answers" PROPERTIES
  PASS_REGULAR_EXPRESSION "flips 0.1.*mean all-best fraction")
add_test(NAME "cli: personal_casts --help" COMMAND $<TARGET_FILE:personal_casts> --help)
set_tests_properties("cli: personal_casts --help" PROPERTIES PASS_REGULAR_EXPRESSION "usage: ")
add_test(NAME "cli: personal_casts refuses a bad option value" COMMAND $<TARGET_FILE:personal_casts> --flip 0.9)
set_tests_properties("cli: personal_casts refuses a bad option value" PROPERTIES WILL_FAIL ON)
