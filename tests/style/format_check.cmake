# Fails when a C++ source of the project is not formatted as .clang-format says.
# cmake -DCLANG_FORMAT=... -DSOURCE_DIR=... -P format_check.cmake
file(GLOB_RECURSE sources RELATIVE "${SOURCE_DIR}"
  "${SOURCE_DIR}/include/*.hpp" "${SOURCE_DIR}/examples/*.hpp" "${SOURCE_DIR}/examples/*.cpp"
  "${SOURCE_DIR}/tests/*.hpp" "${SOURCE_DIR}/tests/*.cpp" "${SOURCE_DIR}/benchmarks/*.hpp"
  "${SOURCE_DIR}/benchmarks/*.cpp" "${SOURCE_DIR}/ros/*.hpp" "${SOURCE_DIR}/ros/*.cpp"
  "${SOURCE_DIR}/python/*.hpp" "${SOURCE_DIR}/python/*.cpp")
list(LENGTH sources n)
if(n EQUAL 0)
  message(FATAL_ERROR "no sources found under ${SOURCE_DIR}")
endif()
execute_process(COMMAND "${CLANG_FORMAT}" --dry-run --Werror ${sources}
  WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  string(SUBSTRING "${err}" 0 4000 head)
  message(FATAL_ERROR "${head}\nnot formatted (run: clang-format-14 -i on the files named above)")
endif()
message(STATUS "${n} sources formatted")
