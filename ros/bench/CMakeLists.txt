# The node under load against a real master (load.sh runs it): a plain program, no Google
# Benchmark (it measures the transport's latency, not a loop).
add_executable(proxemics_ros_load EXCLUDE_FROM_ALL ros_load.cpp)
proxemics_ros_program(proxemics_ros_load)
add_dependencies(proxemics_benchmarks proxemics_ros_load)

# The node's benchmark (Google Benchmark), as benchmarks/ builds its programs.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  return()
endif()
add_executable(ros_node EXCLUDE_FROM_ALL ros_node.cpp)
proxemics_ros_program(ros_node)
add_dependencies(proxemics_benchmarks ros_node)
target_link_libraries(ros_node PRIVATE benchmark::benchmark)
target_compile_definitions(ros_node PRIVATE PROXEMICS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# No -march=native: the node is built without it, and this measures the node's code.
