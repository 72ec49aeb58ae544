# personal_robot: two runs on one memory file (the second resumes and starts from what the first
# learned), a corrupt or refused memory file (exit 1 with the io::Error message, file untouched),
# a warning for an id whose social factors changed, usage and option errors, and a failing
# standard output. In script mode (cmake -P) this file is
# the checker.
if(CMAKE_SCRIPT_MODE_FILE)
  cmake_policy(SET CMP0007 NEW)  # list() keeps empty elements ("--memory" with an empty value)
  function(run_robot)
    execute_process(COMMAND "${PROGRAM}" ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    set(rc "${rc}" PARENT_SCOPE)
    set(out "${out}" PARENT_SCOPE)
    set(err "${err}" PARENT_SCOPE)
  endfunction()
  # "inside at this run's first trial: F of N people; over the run: X of Y approaches"
  function(inside_counts text prefix)
    if(NOT text MATCHES "inside at this run's first trial: ([0-9]+) of ([0-9]+) people; over the run: ([0-9]+) of ([0-9]+) approaches")
      message(FATAL_ERROR "no summary line in:\n${text}")
    endif()
    set(${prefix}_first "${CMAKE_MATCH_1}" PARENT_SCOPE)
    set(${prefix}_inside "${CMAKE_MATCH_3}" PARENT_SCOPE)
    set(${prefix}_total "${CMAKE_MATCH_4}" PARENT_SCOPE)
  endfunction()

  file(REMOVE_RECURSE "${WORK}")
  file(MAKE_DIRECTORY "${WORK}")
  set(memory "${WORK}/memory.json")

  if(MODE STREQUAL "resume")
    # One run of TRIALS trials on the memory file; `out` is its standard output.
    macro(run_on_memory which)
      run_robot(--memory "${memory}" --trials ${TRIALS})
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "the ${which} run failed (${rc}): ${err}")
      endif()
    endmacro()
    function(expect regex what)  # a function: a macro would parse the regex's escapes again
      if(NOT out MATCHES "${regex}")
        message(FATAL_ERROR "${what}:\n${out}")
      endif()
    endfunction()
    run_on_memory(first)
    expect("new memory " "the first run does not say it starts a new memory")
    expect("\ntrial [^\n]*\n1 +[0-9]+\\.[0-9]+" "the first run does not start at trial 1")
    expect("\n${TRIALS} +[0-9]+\\.[0-9]+" "the first run does not reach trial ${TRIALS}")
    expect("p5 +[0-9.]+ +[0-9.]+  (from trial [0-9]+ on|not at the last trial)" "no per-person band summary")
    inside_counts("${out}" one)
    if(NOT EXISTS "${memory}")
      message(FATAL_ERROR "the first run left no memory file")
    endif()
    run_on_memory(second)
    expect("loaded 5 people, ${TRIALS} trials each from [^\n]*memory.json\nresuming" "the second run does not say it resumed")
    math(EXPR next "${TRIALS} + 1")
    expect("\ntrial [^\n]*\n${next} +[0-9]+\\.[0-9]+" "the second run does not continue at trial ${next}")
    inside_counts("${out}" two)
    # Learned, not replayed: the second run is inside the band more often, from its first trial.
    math(EXPR lhs "${two_inside} * ${one_total}")
    math(EXPR rhs "${one_inside} * ${two_total}")
    if(NOT lhs GREATER rhs OR two_first LESS one_first)
      message(FATAL_ERROR "the second run (${two_first} people inside at its first trial, ${two_inside} of ${two_total} "
                          "approaches) is not better than the first (${one_first}, ${one_inside} of ${one_total})")
    endif()
    message(STATUS "inside the band: first run ${one_inside}/${one_total}, second run ${two_inside}/${two_total}")
  elseif(MODE STREQUAL "refused")
    # A truncated file and a well-formed one the reader refuses: exit 1, the io::Error message,
    # the file byte for byte as it was.
    foreach(content "{\"format\": \"proxemics.personal_memory\", \"version\": 1"
                    "{\"format\": \"proxemics.personal_memory\", \"version\": 99}")
      file(WRITE "${memory}" "${content}")
      file(SHA256 "${memory}" before)
      run_robot(--memory "${memory}" --trials 2)
      file(SHA256 "${memory}" after)
      if(NOT rc EQUAL 1)
        message(FATAL_ERROR "a refused memory file gave exit ${rc}, expected 1: ${out}${err}")
      endif()
      if(NOT err MATCHES "memory.json: (line [0-9]+, column [0-9]+: not valid JSON: syntax error|version: is 99, newer than this library reads)")
        message(FATAL_ERROR "no io::Error message naming the file and the problem:\n${err}")
      endif()
      if(NOT before STREQUAL after)
        message(FATAL_ERROR "the refused memory file was changed")
      endif()
      if(EXISTS "${memory}.tmp")
        message(FATAL_ERROR "a temporary file was left beside the refused memory file")
      endif()
    endforeach()
  elseif(MODE STREQUAL "other")
    # The memory of one scenario, then a scenario whose p1 has another relationship degree: a
    # warning naming p1 (the memory keys people by id), and the run goes on.
    run_robot(--memory "${memory}" --trials 1 --scenario "${SCENARIO}")
    file(READ "${SCENARIO}" text)
    string(REPLACE "\"relationship\": 0.8" "\"relationship\": 0.3" text "${text}")
    file(WRITE "${WORK}/other.json" "${text}")
    run_robot(--memory "${memory}" --trials 1 --scenario "${WORK}/other.json")
    if(NOT rc EQUAL 0 OR NOT err MATCHES "warning: 'p1' in [^\n]*memory.json had another gender or relationship")
      message(FATAL_ERROR "no warning for p1 (exit ${rc}):\n${err}")
    endif()
    if(err MATCHES "'p[2-5]'")
      message(FATAL_ERROR "a warning for a person whose factors did not change:\n${err}")
    endif()
  elseif(MODE STREQUAL "usage")
    run_robot(--help)
    if(NOT rc EQUAL 0 OR NOT out MATCHES "^usage: .*--memory FILE" OR NOT out MATCHES "--answer KIND")
      message(FATAL_ERROR "--help: exit ${rc}, output:\n${out}${err}")
    endif()
    foreach(case "--trials;0;--trials" "--answer;maybe;--answer" "--flip;0.7;--flip" "--seed;-1;--seed"
                 "--colour;red;--colour" "--memory;;--memory" "--trials;5;--memory FILE is required")
      list(GET case 0 option)
      list(GET case 1 value)
      list(GET case 2 named)
      run_robot(${option} "${value}")
      if(NOT rc EQUAL 2 OR NOT err MATCHES "${named}")
        message(FATAL_ERROR "'${option} ${value}': exit ${rc} (expected 2), stderr not naming '${named}':\n${err}")
      endif()
    endforeach()
  elseif(MODE STREQUAL "full")
    foreach(args "--help" "--memory;${memory};--trials;2")
      execute_process(COMMAND "${PROGRAM}" ${args} OUTPUT_FILE /dev/full RESULT_VARIABLE rc ERROR_VARIABLE err)
      if(NOT rc EQUAL 1 OR NOT err MATCHES "^personal_robot: cannot write standard output: No space left on device")
        message(FATAL_ERROR "'${args}' > /dev/full: exit ${rc}, stderr:\n${err}")
      endif()
    endforeach()
  else()
    message(FATAL_ERROR "unknown MODE '${MODE}'")
  endif()
  return()
endif()

set(_personal_robot_checker "${CMAKE_CURRENT_LIST_FILE}")
function(proxemics_personal_robot_test mode name)
  add_test(NAME "cli: personal_robot ${name}"
    COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:personal_robot> -DMODE=${mode} -DTRIALS=20
            -DSCENARIO=${PROJECT_SOURCE_DIR}/examples/scenarios/people5.json
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/personal_robot/${mode} -P "${_personal_robot_checker}")
endfunction()
proxemics_personal_robot_test(resume "resumes from its memory file and is inside the band more often")
proxemics_personal_robot_test(refused "refuses a corrupt memory file and leaves it untouched")
proxemics_personal_robot_test(other "warns when an id's social factors differ from the memory's")
proxemics_personal_robot_test(usage "--help and bad options")
if(EXISTS /dev/full)
  proxemics_personal_robot_test(full "exits 1 when standard output fails")
endif()
# Every option changes what is learned (the memory file), on a new memory each run; --noise
# with reward answers. The file records the memory's seed and each person's random stream
# state, which --seed changes whatever is learned: they are left out of the comparison.
set(_pr_memory "${CMAKE_CURRENT_BINARY_DIR}/personal_robot/options.json")
set(_pr_people4 "${PROJECT_SOURCE_DIR}/examples/scenarios/people4_facing_in.json")
set(_pr_options_script "${CMAKE_CURRENT_LIST_DIR}/scripts/options_change.cmake")
add_test(NAME "cli: personal_robot every option changes the memory"
  COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:personal_robot> "-DBASE=--memory|${_pr_memory}|--trials|2"
          "-DVARIANTS=--flip|0.3;--answer|reward;--answer|reaction;--scenario|${_pr_people4}"
          -DRESULT=${_pr_memory} -DREMOVE=${_pr_memory} [=[-DDROP="(seed|rng_state)": *"?[0-9]+"?]=]
          -P "${_pr_options_script}")
# The seed drives the answers' noise: with flipped answers it changes the memory (yes/no answers
# without flips draw no random number). 2^32 cut to 32 bits would be seed 0, whose memory differs
# (the seed and the streams the file records are left out of the comparison).
add_test(NAME "cli: personal_robot takes a 64-bit seed whole"
  COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:personal_robot>
          "-DBASE=--memory|${_pr_memory}.seed|--trials|2|--flip|0.3" "-DREFERENCE=--seed|0"
          "-DVARIANTS=--seed|4294967296" -DRESULT=${_pr_memory}.seed -DREMOVE=${_pr_memory}.seed
          [=[-DDROP="(seed|rng_state)": *"?[0-9]+"?]=] -P "${_pr_options_script}")
add_test(NAME "cli: personal_robot --noise changes reward answers"
  COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:personal_robot>
          "-DBASE=--memory|${_pr_memory}.reward|--trials|2|--answer|reward" "-DVARIANTS=--noise|0.5"
          -DRESULT=${_pr_memory}.reward -DREMOVE=${_pr_memory}.reward -P "${_pr_options_script}")
