# Strict warnings for the project's own programs (tests, examples, benchmarks), never for the
# interface target that users link.
set(PROXEMICS_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wconversion -Wshadow)
if(PROXEMICS_WERROR)
  list(APPEND PROXEMICS_WARNING_FLAGS -Werror)
endif()
set(PROXEMICS_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

function(proxemics_strict target)
  target_compile_options(${target} PRIVATE ${PROXEMICS_WARNING_FLAGS})
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  if(PROXEMICS_SANITIZE)
    # GCC 12 reports false -Wmaybe-uninitialized inside libstdc++ (std::regex, std::function)
    # when instrumenting with ASan; the Release build keeps the warning.
    target_compile_options(${target} PRIVATE ${PROXEMICS_SANITIZER_FLAGS}
      $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# A program that only drives tests (the Python tests' reference program, the ROS integration
# test's client): -O1 in Release builds, where -O3 would double its compile for a speed no test
# needs. The library code it runs gives the same doubles (no -ffast-math, no FMA at either level),
# which the bit-for-bit tests check.
function(proxemics_test_driver target)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
endfunction()
