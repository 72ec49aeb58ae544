# The experiment's programs on short runs: they print the paper's numbers beside ours and reject
# bad arguments and bad scenario files. Each test checks the exit status it expects
# (scripts/check.cmake) and a message of its own case.
include("${CMAKE_CURRENT_LIST_DIR}/scripts/check_function.cmake")  # proxemics_cli_check()
set(_xp_people3 "${PROJECT_SOURCE_DIR}/examples/scenarios/people3.json")
proxemics_cli_check(NAME "table2 short run" PROGRAM table2 RC 0 ARGS "--seeds|2|--iterations|300|--scenario|${_xp_people3}"
  STDOUT "paper \\(its own units\\).*learned, personal memory.*learned, one shared model.*holds: +personal: every person at a best state")
proxemics_cli_check(NAME "table3 rejects an unknown flag" PROGRAM table3 RC 2 ARGS "--sedes|3" STDOUT "^$"
                    STDERR "^table3: --sedes: unknown option\nusage: table3 ")
proxemics_cli_check(NAME "table2 rejects a missing scenario" PROGRAM table2 RC 1 ARGS "--scenario|/nonexistent.json"
                    STDERR "^table2: /nonexistent.json: cannot open: No such file or directory")
proxemics_cli_check(NAME "robot_study converges for the five subjects" PROGRAM robot_study RC 0
                    STDOUT "\n5 of 5 subjects: the interaction distance converges into")
# The band reward peaks at the ground truth of the paper's scenario (Eq. 11, docs/reproduction.md), among all 165
# strictly ordered means states.
proxemics_cli_check(NAME "reward_landscape ranks the ground truth first" PROGRAM reward_landscape RC 0
                    ARGS "${_xp_people3}|--strict|--top|2" STDOUT "\nground truth \\(0.20, 0.50, 0.80\\): rank 1 of 165\n")
proxemics_cli_check(NAME "reward_landscape rejects a missing scenario" PROGRAM reward_landscape RC 2 STDOUT "^$"
                    STDERR "^reward_landscape: no scenario file given\nusage: reward_landscape ")

# Personal proxemics on random casts (docs/reproduction.md): a short run must end with every
# person of both casts at a best state (deterministic answers), and the options must be checked.
proxemics_cli_check(NAME "personal_casts learns two random casts" PROGRAM personal_casts RC 0
                    ARGS "--casts|2|--seeds|3|--tours|200" STDOUT "\nmean all-best fraction 1.000, worst 1.00")
proxemics_cli_check(NAME "personal_casts with noisy yes/no answers" PROGRAM personal_casts RC 0
                    ARGS "--casts|1|--seeds|3|--tours|200|--answer|yes-no|--flip|0.1"
                    STDOUT "answers: yes-no, [^\n]*flips 0.1[,;\n].*\nmean all-best fraction ")
proxemics_cli_check(NAME "personal_casts --help" PROGRAM personal_casts RC 0 ARGS "--help" STDOUT "^usage: personal_casts .*--help")
proxemics_cli_check(NAME "personal_casts refuses a bad option value" PROGRAM personal_casts RC 2 ARGS "--flip|0.9"
                    STDOUT "^$" STDERR [=[^personal_casts: --flip: '0.9' is out of range \[0, 0.5\]]=])
