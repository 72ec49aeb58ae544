# The ROS integration test: rosmaster, proxemics_node and the client, under CTest.
add_executable(proxemics_ros_client client.cpp)
proxemics_ros_program(proxemics_ros_client)
if(PROXEMICS_ROSMASTER)
  add_test(NAME "ros: node against a real rosmaster (people, grid, markers, make_plan, memory)"
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/integration.sh" $<TARGET_FILE:proxemics_node>
            $<TARGET_FILE:proxemics_ros_client> "${CMAKE_CURRENT_BINARY_DIR}/integration")
  set_tests_properties("ros: node against a real rosmaster (people, grid, markers, make_plan, memory)"
    PROPERTIES TIMEOUT 120)
else()
  message(STATUS "proxemics: rosmaster not found, the ROS integration test is not run")
endif()
