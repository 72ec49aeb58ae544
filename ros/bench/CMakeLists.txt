# The node's benchmark (Google Benchmark), as benchmarks/ builds its programs.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  return()
endif()
find_package(Threads REQUIRED)
add_executable(ros_node ros_node.cpp)
proxemics_ros_program(ros_node)
target_link_libraries(ros_node PRIVATE benchmark::benchmark Threads::Threads)
target_compile_definitions(ros_node PRIVATE PROXEMICS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# No -march=native: the node is built without it, and this measures the node's code.
