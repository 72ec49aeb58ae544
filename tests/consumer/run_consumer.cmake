# Run with cmake -P. Installs proxemics (MODE=installed) or points at its sources
# (MODE=subdir), then configures, builds and runs a consumer project.
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGV}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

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
      -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${prefix} -DEXPECT_OMPL=${EXPECT_OMPL}
      -DREADME_PROGRAM=${WORK_DIR}/readme.cpp)
else()
  run("${CMAKE_COMMAND}" -S "${CONSUMER_DIR}" -B "${WORK_DIR}/build"
      -DCMAKE_CXX_COMPILER=${CXX} -DPROXEMICS_SOURCE_DIR=${PROXEMICS_SOURCE_DIR})
endif()
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/consumer")
if(MODE STREQUAL "installed")
  run("${WORK_DIR}/build/readme")
endif()
