# The OMPL example plans through the adapter and reports a solved, scored path; its options are
# checked by examples/common/cli.hpp (exit status 2, the option named).
if(PROXEMICS_HAVE_OMPL)
  add_test(NAME "cli: ompl_social_planning solves with OMPL TRRT"
           COMMAND $<TARGET_FILE:ompl_social_planning> --planner trrt --seed 3 --time 5)
  set_tests_properties("cli: ompl_social_planning solves with OMPL TRRT" PROPERTIES
    PASS_REGULAR_EXPRESSION "summary solved=1 planner=trrt time_ms=[0-9.]+ length=[0-9.]+ mechanical_work=[0-9.]+")
  add_test(NAME "cli: ompl_social_planning rejects an unknown planner"
           COMMAND sh -c "\"$1\" --planner astar; echo exit=$?" ompl_social_planning
                   $<TARGET_FILE:ompl_social_planning>)
  set_tests_properties("cli: ompl_social_planning rejects an unknown planner" PROPERTIES
    PASS_REGULAR_EXPRESSION "^ompl_social_planning: --planner: must be trrt, bitrrt or rrtstar, got 'astar'\n.*exit=2\n$")
  add_test(NAME "cli: ompl_social_planning rejects a zero time budget"
           COMMAND $<TARGET_FILE:ompl_social_planning> --time 0)
  set_tests_properties("cli: ompl_social_planning rejects a zero time budget" PROPERTIES
    PASS_REGULAR_EXPRESSION "--time: '0' is out of range \\(0, 86400\\]")
endif()
