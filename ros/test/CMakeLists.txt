# The ROS integration test: rosmaster, proxemics_node and the client, under CTest.
add_executable(proxemics_ros_client client.cpp)
proxemics_ros_program(proxemics_ros_client)
proxemics_test_driver(proxemics_ros_client)
if(PROXEMICS_ROSMASTER)
  add_test(NAME "ros: node against a real rosmaster (people, grid, markers, make_plan, memory)"
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/integration.sh" $<TARGET_FILE:proxemics_node>
            $<TARGET_FILE:proxemics_ros_client> "${CMAKE_CURRENT_BINARY_DIR}/integration")
  set_tests_properties("ros: node against a real rosmaster (people, grid, markers, make_plan, memory)"
    PROPERTIES TIMEOUT 120)
else()
  message(STATUS "proxemics: rosmaster not found, the ROS integration test is not run")
endif()

# The pieces without a master (Catch2, the runner of tests/).
find_package(Catch2 2.13 REQUIRED)
include(Catch)
add_executable(test_ros units.cpp $<TARGET_OBJECTS:proxemics_catch_main>)
proxemics_ros_program(test_ros)
target_link_libraries(test_ros PRIVATE Catch2::Catch2)
target_compile_definitions(test_ros PRIVATE PROXEMICS_ROS_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}")
catch_discover_tests(test_ros TEST_PREFIX "ros: ")
