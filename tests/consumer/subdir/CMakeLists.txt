cmake_minimum_required(VERSION 3.16)
project(proxemics_subdir_consumer LANGUAGES CXX)

# Embedded: tests, examples and benchmarks are off by default when not top level.
add_subdirectory("${PROXEMICS_SOURCE_DIR}" proxemics)
add_executable(consumer ../main.cpp)
target_link_libraries(consumer PRIVATE proxemics::proxemics)
