# The Python module's tests: every python/tests/test_*.py is a CTest test, run by Debian's pytest
# on the built module. pytest exits non-zero on a failure, an error and when it collects no test
# (status 5), so each of those fails the CTest test. reference.cpp is the C++ side of the
# bit-for-bit comparisons (its path reaches the tests as PROXEMICS_REFERENCE).
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import pytest"
                RESULT_VARIABLE _pytest_rc OUTPUT_QUIET ERROR_QUIET)
if(NOT _pytest_rc EQUAL 0)
  message(STATUS "proxemics: pytest not found for ${Python3_EXECUTABLE} (python3-pytest): the Python tests are skipped")
  return()
endif()
add_executable(proxemics_python_reference reference.cpp)
target_link_libraries(proxemics_python_reference PRIVATE proxemics::proxemics proxemics::io)
proxemics_strict(proxemics_python_reference)
proxemics_test_driver(proxemics_python_reference)

file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(_test IN LISTS _tests)
  get_filename_component(_name "${_test}" NAME)
  add_test(NAME "python: ${_name}"
    COMMAND "${CMAKE_COMMAND}" -E env "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
            "PROXEMICS_REFERENCE=$<TARGET_FILE:proxemics_python_reference>"
            "PROXEMICS_SOURCE_DIR=${PROJECT_SOURCE_DIR}" MPLBACKEND=Agg PYTHONDONTWRITEBYTECODE=1
            "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${_test}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
endforeach()

# The runner itself: pytest collecting no test must fail (status 5), as the tests above rely on.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/collects_nothing/test_nothing.py" "NOT_A_TEST = 1\n")
add_test(NAME "python: pytest collecting no test fails"
  COMMAND "${CMAKE_COMMAND}" -E env PYTHONDONTWRITEBYTECODE=1
          "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
          "${CMAKE_CURRENT_BINARY_DIR}/collects_nothing/test_nothing.py")
set_tests_properties("python: pytest collecting no test fails" PROPERTIES WILL_FAIL TRUE)

# The example a researcher starts from, with matplotlib's non-interactive backend.
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import matplotlib"
                RESULT_VARIABLE _mpl_rc OUTPUT_QUIET ERROR_QUIET)
if(_mpl_rc EQUAL 0)
  add_test(NAME "python: examples/python/room.py (Agg backend)"
    COMMAND "${CMAKE_COMMAND}" -E env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" MPLBACKEND=Agg
            "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/examples/python/room.py"
            --output "${CMAKE_CURRENT_BINARY_DIR}/example_output")
else()
  message(STATUS "proxemics: matplotlib not found (python3-matplotlib): examples/python is not tested")
endif()
