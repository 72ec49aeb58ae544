# The OMPL example plans through the adapter and reports a solved, scored path.
if(PROXEMICS_HAVE_OMPL)
  add_test(NAME "cli: ompl_social_planning solves with OMPL TRRT"
           COMMAND $<TARGET_FILE:ompl_social_planning> --planner trrt --seed 3 --time 5)
  set_tests_properties("cli: ompl_social_planning solves with OMPL TRRT" PROPERTIES
    PASS_REGULAR_EXPRESSION "summary solved=1 planner=trrt time_ms=[0-9.]+ length=[0-9.]+ mechanical_work=[0-9.]+")
  add_test(NAME "cli: ompl_social_planning rejects an unknown planner"
           COMMAND $<TARGET_FILE:ompl_social_planning> --planner astar)
  set_tests_properties("cli: ompl_social_planning rejects an unknown planner" PROPERTIES
    PASS_REGULAR_EXPRESSION "--planner must be trrt, bitrrt or rrtstar")
endif()
