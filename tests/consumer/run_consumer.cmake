# Run with cmake -P. Installs proxemics (MODE=installed) or points at its sources
# (MODE=subdir), then configures, builds and runs a consumer project.
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGV}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

# The consumer builds in the standard of the build that runs it (CXX_STANDARD, empty: the
# compiler's default, at least C++17 through proxemics' compile feature).
set(standard "")
if(CXX_STANDARD)
  set(standard "-DCMAKE_CXX_STANDARD=${CXX_STANDARD}")
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
if(MODE STREQUAL "installed")
  # The program README.md opens with (its first ```cpp block), built as it stands there.
  file(READ "${PROXEMICS_SOURCE_DIR}/README.md" readme)
  string(FIND "${readme}" "```cpp\n" begin)
  if(begin EQUAL -1)
    message(FATAL_ERROR "README.md has no ```cpp block")
  endif()
  math(EXPR begin "${begin} + 7")
  string(SUBSTRING "${readme}" ${begin} -1 rest)
  string(FIND "${rest}" "```" end)
  string(SUBSTRING "${rest}" 0 ${end} program)
  file(WRITE "${WORK_DIR}/readme.cpp" "${program}")
  set(prefix "${WORK_DIR}/prefix")
  run("${CMAKE_COMMAND}" --install "${PROXEMICS_BINARY_DIR}" --prefix "${prefix}")
  run("${CMAKE_COMMAND}" -S "${CONSUMER_DIR}" -B "${WORK_DIR}/build"
      -DCMAKE_CXX_COMPILER=${CXX} ${standard} -DCMAKE_PREFIX_PATH=${prefix} -DEXPECT_OMPL=${EXPECT_OMPL}
      -DREADME_PROGRAM=${WORK_DIR}/readme.cpp
      -DEXPECT_IO=${EXPECT_IO} -DPROXEMICS_README=${PROXEMICS_SOURCE_DIR}/README.md)
else()
  run("${CMAKE_COMMAND}" -S "${CONSUMER_DIR}" -B "${WORK_DIR}/build"
      -DCMAKE_CXX_COMPILER=${CXX} ${standard} -DPROXEMICS_SOURCE_DIR=${PROXEMICS_SOURCE_DIR})
endif()
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/consumer")
if(MODE STREQUAL "installed")
  run("${WORK_DIR}/build/readme")
endif()

# The README's "On your robot" program (installed mode, io component): two runs on one memory
# file, the second loading what the first saved.
if(EXISTS "${WORK_DIR}/build/on_your_robot")
  file(MAKE_DIRECTORY "${WORK_DIR}/robot")
  foreach(_run 1 2)
    execute_process(COMMAND "${WORK_DIR}/build/on_your_robot" WORKING_DIRECTORY "${WORK_DIR}/robot"
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0 OR NOT out MATCHES "^reached the goal tolerance, [0-9]+ waypoints, [0-9.]+ m from ann\n$")
      message(FATAL_ERROR "on_your_robot run ${_run} (exit ${rc}):\n${out}${err}")
    endif()
    message(STATUS "on_your_robot run ${_run}: ${out}")
  endforeach()
  file(READ "${WORK_DIR}/robot/memory.json" _memory)
  if(NOT _memory MATCHES "\"id\": \"ann\"" OR NOT _memory MATCHES "\"trials\": 2")
    message(FATAL_ERROR "after two runs the memory file does not hold ann's two answers:\n${_memory}")
  endif()
elseif(MODE STREQUAL "installed" AND EXPECT_IO)
  message(FATAL_ERROR "the io component is installed but on_your_robot was not built")
endif()
