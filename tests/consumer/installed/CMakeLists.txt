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

# The second program: README.md's "On your robot" block, extracted from the README at configure
# time so the two cannot drift (at most 25 lines; the core, the io component and nothing else).
find_package(proxemics 0.1 QUIET COMPONENTS io)
if(EXPECT_IO AND NOT TARGET proxemics::io)
  message(FATAL_ERROR "this install was built with the io component, but proxemics::io is missing")
endif()
if(TARGET proxemics::io)
  file(READ "${PROXEMICS_README}" _readme)
  if(NOT _readme MATCHES "<!-- on-your-robot: [^\n]*-->\n```cpp\n([^`]*)```")
    message(FATAL_ERROR "${PROXEMICS_README}: no code block after the on-your-robot marker")
  endif()
  set(_code "${CMAKE_MATCH_1}")
  string(REGEX MATCHALL "\n" _lines "${_code}")
  list(LENGTH _lines _count)
  if(_count GREATER 25)
    message(FATAL_ERROR "the README's 'On your robot' program has ${_count} lines, at most 25 are promised")
  endif()
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/on_your_robot.cpp" "${_code}")
  add_executable(on_your_robot "${CMAKE_CURRENT_BINARY_DIR}/on_your_robot.cpp")
  target_link_libraries(on_your_robot PRIVATE proxemics::proxemics proxemics::io)
  # The README's code must be clean under the project's own warnings.
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(on_your_robot PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror)
  endif()
endif()
