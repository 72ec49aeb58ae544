# Every program fails clearly (issue 15): a bad command line is exit status 2 with
# "<program>: <option>: <reason>"; lost output, a bad file or any error is exit status 1 with a
# message naming the file or key; --help is exit status 0 with the usage on stdout. One test per
# class of failure; tests/cli/<program>.cmake hold the programs' own cases.
include("${CMAKE_CURRENT_LIST_DIR}/scripts/check_function.cmake")  # proxemics_cli_check()
set(_out "${PROJECT_BINARY_DIR}/tests/cli_failures")
file(MAKE_DIRECTORY "${_out}")
set(_people3 "${PROJECT_SOURCE_DIR}/examples/scenarios/people3.json")
set(_two "${PROJECT_SOURCE_DIR}/tests/data/social/field_eval_two.json")
set(_fll "${PROJECT_SOURCE_DIR}/examples/data/paper_social_relationship.fll")
set(_tiny "--seeds|1|--iterations|20|--threads|1")  # table2 in well under a second

set(_programs table2 table3 robot_study access_control visit_order fis_eval field_eval reward_landscape)

# --help: the usage on stdout, exit status 0; lost (stdout on /dev/full): exit status 1.
foreach(_p IN LISTS _programs)
  proxemics_cli_check(NAME "${_p} --help prints the usage" PROGRAM ${_p} RC 0 ARGS "--help"
                      STDOUT "^usage: ${_p} .*--help")
  proxemics_cli_check(NAME "${_p} -h on a full disk fails" PROGRAM ${_p} RC 1 ARGS "-h" STDOUT_FILE /dev/full
                      STDERR "^${_p}: cannot write standard output: No space left on device")
  proxemics_cli_check(NAME "${_p} refuses an unknown option" PROGRAM ${_p} RC 2 ARGS "--frobnicate"
                      STDERR "^${_p}: --frobnicate: unknown option\nusage: ${_p} ")
endforeach()

# ---- Crashes: out-of-range learning parameters and huge counts are refused before any work.
proxemics_cli_check(NAME "robot_study refuses --trials 0" PROGRAM robot_study RC 2 ARGS "--trials|0"
                    STDERR [=[^robot_study: --trials: ]=])
proxemics_cli_check(NAME "robot_study caps --trials" PROGRAM robot_study RC 2 ARGS "--trials|1000000000"
                    STDERR [=[--trials: '1000000000' is out of range \[1, 1000000\]]=])
proxemics_cli_check(NAME "table2 caps --seeds" PROGRAM table2 RC 2 ARGS "--seeds|18446744073709551615"
                    STDERR [=[^table2: --seeds: '18446744073709551615' is out of range \[1, 100000\]]=])
proxemics_cli_check(NAME "table2 caps seeds x iterations by memory" PROGRAM table2 RC 2
                    ARGS "--seeds|100000|--iterations|10000000|--scenario|${_people3}"
                    STDERR "--seeds: 100000 seeds x 10000000 iterations .* MB of run records, more than the limit of 2048 MB")
proxemics_cli_check(NAME "visit_order caps --population" PROGRAM visit_order RC 2 ARGS "--population|18446744073709551615"
                    STDERR [=[--population: '18446744073709551615' is out of range \[2, 10000\]]=])
proxemics_cli_check(NAME "field_eval caps the grid's cells" PROGRAM field_eval RC 2 ARGS "${_two}|--grid|1e-9|--pgm|${_out}/tiny"
                    STDERR "--grid: '1e-09' gives .* cells .* more than the limit of 25000000")

# ---- Lost output reported as success.
proxemics_cli_check(NAME "table2 run with stdout on a full disk fails" PROGRAM table2 RC 1
                    ARGS "${_tiny}|--scenario|${_people3}" STDOUT_FILE /dev/full
                    STDERR "^table2: cannot write standard output: No space left on device")
proxemics_cli_check(NAME "table2 --json on a full disk fails" PROGRAM table2 RC 1
                    ARGS "${_tiny}|--scenario|${_people3}|--json|/dev/full"
                    STDERR "table2: cannot write /dev/full: No space left on device")
proxemics_cli_check(NAME "table2 --data into a missing directory fails before the runs" PROGRAM table2 RC 1
                    ARGS "--data|${_out}/no/such/dir|--scenario|${_people3}"
                    STDERR "table2: cannot write ${_out}/no/such/dir/")
proxemics_cli_check(NAME "robot_study --data on a full disk fails" PROGRAM robot_study RC 1
                    ARGS "--trials|5|--data|/dev/full" STDERR "robot_study: cannot write /dev/full: No space left on device")
proxemics_cli_check(NAME "field_eval points with stdout on a full disk fail" PROGRAM field_eval RC 1
                    ARGS "${_two}" INPUT "${PROJECT_SOURCE_DIR}/tests/data/social/field_eval_points.txt"
                    STDOUT_FILE /dev/full STDERR "field_eval: cannot write standard output: No space left on device")
proxemics_cli_check(NAME "field_eval --pgm on a full disk fails" PROGRAM field_eval RC 1
                    ARGS "${_two}|--grid|0.05|--pgm|${_out}/full" LINK "${_out}/full.pgm" LINK_TO /dev/full
                    STDERR "cannot write '${_out}/full.pgm': No space left on device")
proxemics_cli_check(NAME "fis_eval with stdout on a full disk fails" PROGRAM fis_eval RC 1
                    ARGS "${_fll}" INPUT "${PROJECT_SOURCE_DIR}/tests/data/fuzzy/paper_social_relationship.rows"
                    STDOUT_FILE /dev/full STDERR "fis_eval: cannot write standard output: No space left on device")
proxemics_cli_check(NAME "access_control with stdout on a full disk fails" PROGRAM access_control RC 1
                    ARGS "--steps|1000" STDOUT_FILE /dev/full STDERR "access_control: cannot write standard output")

# ---- Silent wrong answers.
proxemics_cli_check(NAME "field_eval refuses --grid 1e308" PROGRAM field_eval RC 2 ARGS "${_two}|--grid|1e308|--pgm|${_out}/huge"
                    STDERR [=[--grid: '1e308' is out of range \(0, 1000\]]=])
proxemics_cli_check(NAME "fis_eval refuses an overflowing first row" PROGRAM fis_eval RC 1 ARGS "${_fll}"
                    INPUT "${CMAKE_CURRENT_LIST_DIR}/data/overflow.rows"
                    STDERR "^fis_eval: stdin:1: expected numbers, got '1e400' \\(not a number, or out of the range of double\\)")
proxemics_cli_check(NAME "a scenario's feedback.k1 is bounded" PROGRAM table2 RC 1 ARGS "${_tiny}|--scenario|@VARIANT@"
                    VARIANT_FROM [=["k1": 1.0]=] VARIANT_TO [=["k1": 1e308]=]
                    STDERR [=[\.json: experiment\.feedback\.k1: must be in \[1e-06, 1e\+06\]]=])
proxemics_cli_check(NAME "a scenario's feedback.c_per_person is bounded" PROGRAM table2 RC 1 ARGS "${_tiny}|--scenario|@VARIANT@"
                    VARIANT_FROM [=["c_per_person": 3.0]=] VARIANT_TO [=["c_per_person": 1e308]=]
                    STDERR [=[\.json: experiment\.feedback\.c_per_person: must be in \[1e-06, 1e\+06\]]=])
proxemics_cli_check(NAME "a scenario's means.grid_step is bounded" PROGRAM reward_landscape RC 1 ARGS "@VARIANT@"
                    VARIANT_FROM [=["grid_step": 0.1]=] VARIANT_TO [=["grid_step": 0.0001]=]
                    STDERR [=[\.json: experiment\.means\.grid_step: must be in \[0\.02, 0\.5\] \(the reader's bound\)]=])
# means.spread is used: table2's numbers change with it.
add_test(NAME "cli: table2 output changes with means.spread"
  COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:table2>" "-DARGS=${_tiny}|--scenario"
          "-DSCENARIO=${_people3}" "-DVARIANT=${_out}/spread_0.3.json" [=[-DFROM="spread": 0.15]=]
          [=[-DTO="spread": 0.3]=] -P "${CMAKE_CURRENT_LIST_DIR}/scripts/differs.cmake")

# ---- Unreproducible: a 64-bit seed is used whole, one past it is refused.
# (robot_study has no seed: its subjects answer by their hidden boundaries and the memory's yes/no
# posterior draws no random number, so a seed would change nothing; personal_robot's seed drives
# the flipped answers: tests/cli/personal_robot.cmake.)
proxemics_cli_check(NAME "robot_study refuses --seed (nothing in it is random)" PROGRAM robot_study RC 2
                    ARGS "--seed|1" STDERR "^robot_study: --seed: ")
proxemics_cli_check(NAME "access_control refuses a seed above 2^64 - 1" PROGRAM access_control RC 2
                    ARGS "--seed|18446744073709551616" STDERR "--seed: '18446744073709551616' is not an integer below 2\\^64")

# ---- Weak messages: the file, the line or the key in every message.
proxemics_cli_check(NAME "a scenario that is a directory is named" PROGRAM table2 RC 1 ARGS "--scenario|${_out}"
                    STDERR "^table2: ${_out}: is a directory, not a file")
proxemics_cli_check(NAME "an FLL file that is a directory is named" PROGRAM fis_eval RC 1 ARGS "${_out}"
                    STDERR "^fis_eval: cannot open FLL file '${_out}': it is a directory")
proxemics_cli_check(NAME "a duplicate scenario key is refused" PROGRAM table2 RC 1 ARGS "${_tiny}|--scenario|@VARIANT@"
                    VARIANT_FROM [=["k1": 1.0]=] VARIANT_TO [=["k1": 1.0, "k1": 2.0]=]
                    STDERR [=[\.json: experiment\.feedback\.k1: key given twice in one object]=])
proxemics_cli_check(NAME "a duplicate key in a person is refused with its index" PROGRAM field_eval RC 1 ARGS "@VARIANT@"
                    INPUT "${PROJECT_SOURCE_DIR}/tests/data/social/field_eval_points.txt"
                    VARIANT_FROM [=["gender": "Fe"]=] VARIANT_TO [=["gender": "Fe", "gender": "M"]=]
                    STDERR [=[\.json: people\[[0-9]\]\.gender: key given twice in one object]=])
proxemics_cli_check(NAME "malformed JSON is placed by line and column" PROGRAM reward_landscape RC 1 ARGS "@VARIANT@"
                    VARIANT_FROM [=["k1": 1.0]=] VARIANT_TO [=["k1": 1.0,,]=]
                    STDERR [=[\.json: line [0-9]+, column [0-9]+: not valid JSON: syntax error]=])
proxemics_cli_check(NAME "a missing option value is named" PROGRAM field_eval RC 2 ARGS "${_two}|--grid"
                    STDERR "^field_eval: --grid: needs a value")
proxemics_cli_check(NAME "a malformed count is named" PROGRAM reward_landscape RC 2 ARGS "${_people3}|--top|3x"
                    STDERR "^reward_landscape: --top: '3x' is not a non-negative integer")
proxemics_cli_check(NAME "a duplicate FLL key is refused with both lines" PROGRAM fis_eval RC 1
                    ARGS "${CMAKE_CURRENT_LIST_DIR}/data/duplicate_range.fll" INPUT "${CMAKE_CURRENT_LIST_DIR}/data/overflow.rows"
                    STDERR [=[^fis_eval: [^:]*duplicate_range\.fll:6: duplicate key 'range:' in this section \(first given on line 5\)]=])
proxemics_cli_check(NAME "a number overflowing a double names the file" PROGRAM table2 RC 1 ARGS "${_tiny}|--scenario|@VARIANT@"
                    VARIANT_FROM [=["k1": 1.0]=] VARIANT_TO [=["k1": 1e400]=]
                    STDERR [=[^table2: [^ ]*\.json: not valid JSON: number overflow parsing '1e400']=])
proxemics_cli_check(NAME "fis_eval with stdin a directory fails" PROGRAM fis_eval RC 1 ARGS "${_fll}" INPUT "${_out}"
                    STDERR "^fis_eval: cannot read stdin: Is a directory")
proxemics_cli_check(NAME "field_eval with stdin a directory fails" PROGRAM field_eval RC 1 ARGS "${_two}" INPUT "${_out}"
                    STDERR "^field_eval: cannot read stdin: Is a directory")
if(PROXEMICS_STB_INCLUDE_DIR)
  proxemics_cli_check(NAME "field_eval --png on a full disk fails" PROGRAM field_eval RC 1
                      ARGS "${_two}|--grid|0.05|--png|/dev/full" STDERR "cannot write /dev/full: No space left on device")
endif()
proxemics_cli_check(NAME "an amplitude below the level of B_i is refused" PROGRAM table2 RC 1 ARGS "${_tiny}|--scenario|@VARIANT@"
                    VARIANT_FROM [=["amplitude": 1.0]=] VARIANT_TO [=["amplitude": 1e-300]=]
                    STDERR [=[\.json: field\.amplitude: must be in \(0\.0497871, 1e6\]]=])
