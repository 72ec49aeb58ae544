# Fail tests (Eigen style): each tests/fail/<name>.cpp must compile as it is, and must fail to
# compile with PROXEMICS_FAIL_TEST defined, with a message matching the regular expression
# on its line "// PROXEMICS_FAIL_EXPECT: <regex>". This proves that a type which does not model a
# concept is rejected with a readable message, not pages of template errors alone.
file(GLOB _fail_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(_src IN LISTS _fail_sources)
  get_filename_component(_name "${_src}" NAME_WE)
  file(STRINGS "${_src}" _expect REGEX "^// PROXEMICS_FAIL_EXPECT: ")
  if(NOT _expect)
    message(FATAL_ERROR "${_src} has no '// PROXEMICS_FAIL_EXPECT: <regex>' line")
  endif()
  string(REGEX REPLACE "^// PROXEMICS_FAIL_EXPECT: " "" _expect "${_expect}")
  foreach(_variant ok bad)
    set(_t fail_${_name}_${_variant})
    add_library(${_t} OBJECT "${_src}")
    target_link_libraries(${_t} PRIVATE proxemics::proxemics)
    if(_name MATCHES "^ompl_" AND PROXEMICS_HAVE_OMPL)
      target_link_libraries(${_t} PRIVATE proxemics::ompl)
    endif()
    target_compile_options(${_t} PRIVATE ${PROXEMICS_WARNING_FLAGS})
    if(_variant STREQUAL "bad")
      # The misuse: built only by its test, which must fail with the expected message.
      set_target_properties(${_t} PROPERTIES EXCLUDE_FROM_ALL ON)
      target_compile_definitions(${_t} PRIVATE PROXEMICS_FAIL_TEST)
      add_test(NAME "fail: ${_name}"
        COMMAND "${CMAKE_COMMAND}" --build "${PROJECT_BINARY_DIR}" --target ${_t})
      set_tests_properties("fail: ${_name}" PROPERTIES RESOURCE_LOCK proxemics_build_tree
        PASS_REGULAR_EXPRESSION "${_expect}")
    endif()
    # The correct use ("ok") is part of the normal build (warnings as errors), so it compiles in
    # parallel with the rest instead of one at a time under the test's build lock.
    if(_variant STREQUAL "ok")
      add_dependencies(proxemics_compile_checks ${_t})
    endif()
  endforeach()
endforeach()
