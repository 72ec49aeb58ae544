cmake_minimum_required(VERSION 3.16)
project(proxemics_installed_consumer LANGUAGES CXX)

find_package(proxemics 0.1 REQUIRED)
add_executable(consumer ../main.cpp)
target_link_libraries(consumer PRIVATE proxemics::proxemics)

# The program README.md opens with (extracted by run_consumer.cmake): people -> field -> path.
add_executable(readme "${README_PROGRAM}")
target_link_libraries(readme PRIVATE proxemics::proxemics)
target_compile_features(readme PRIVATE cxx_std_17)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(readme PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror)
endif()

# The optional component: its absence must not break the core package.
find_package(proxemics 0.1 QUIET COMPONENTS ompl)
if(EXPECT_OMPL AND NOT TARGET proxemics::ompl)
  message(FATAL_ERROR "this install was built with OMPL, but proxemics::ompl is missing")
endif()
