# Unit tests: one Catch2 executable per area. Every folder tests/<area>/ that holds .cpp files
# becomes test_<area>, discovered by CTest; adding a test file needs no CMake edit.
# tests/ompl/ is built only when the OMPL component is available.
find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(proxemics_catch_main OBJECT catch_main.cpp)
# Catch2's runner needs no optimization or debug info, and compiling it is the slowest step of
# the test build: -O0 -g0 (the last -O/-g wins) cuts that several-fold.
set_source_files_properties(catch_main.cpp PROPERTIES COMPILE_OPTIONS "-O0;-g0")
target_link_libraries(proxemics_catch_main PUBLIC Catch2::Catch2)
proxemics_strict(proxemics_catch_main)
if(PROXEMICS_SANITIZE)
  # Nor the sanitizers' instrumentation, which doubled its compile: the runner is Catch2's code,
  # not the library's, and ASan and UBSan check the instrumented tests it links with.
  target_compile_options(proxemics_catch_main PRIVATE -fno-sanitize=all)
endif()


file(GLOB _areas LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(_area IN LISTS _areas)
  if(NOT IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${_area}")
    continue()
  endif()
  if(_area MATCHES "^(fail|consumer|fuzz|data|cli|concepts)$")
    continue()
  endif()
  file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${_area}/*.cpp")
  if(NOT _sources)
    continue()
  endif()
  if((_area STREQUAL "ompl" AND NOT PROXEMICS_HAVE_OMPL) OR (_area STREQUAL "io" AND NOT PROXEMICS_HAVE_IO))
    continue()
  endif()
  # PROXEMICS_LIBRARY_TESTS=OFF: the test command's Release build, whose unit tests of the library
  # run in its sanitizer build (and in Release in CI's second tier); the OMPL adapter's stay.
  if(NOT PROXEMICS_LIBRARY_TESTS AND NOT _area STREQUAL "ompl")
    continue()
  endif()
  set(_t test_${_area})
  add_executable(${_t} ${_sources} $<TARGET_OBJECTS:proxemics_catch_main>)
  target_link_libraries(${_t} PRIVATE proxemics::proxemics Catch2::Catch2)
  if(_area STREQUAL "ompl")
    target_link_libraries(${_t} PRIVATE proxemics::ompl)
  endif()
  if(PROXEMICS_HAVE_IO)
    target_link_libraries(${_t} PRIVATE proxemics::io)
  endif()
  target_compile_definitions(${_t} PRIVATE
    PROXEMICS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PROXEMICS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  proxemics_strict(${_t})
  # Each area's files give their helpers names of their own (or share them, as
  # tests/personal/common.hpp), so that an area compiles as one batch.
  if(PROXEMICS_UNITY_TESTS)
    # One batch per area: an area's files share their headers and most of their template
    # instantiations (T-RRT over the social field, the experiment, the engines), which the batch
    # parses, instantiates and optimizes once; the areas' batches keep both cores busy
    # (docs/benchmarks.md, "Build").
    set_target_properties(${_t} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  catch_discover_tests(${_t} TEST_PREFIX "${_area}: " WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
endforeach()

# ---- Tests of the example programs: tests/cli/<name>.cmake hold add_test() calls that run
# the examples (targets of examples/). Only when the examples are built.
if(PROXEMICS_BUILD_EXAMPLES)
  file(GLOB _cli_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cmake")
  foreach(_cli IN LISTS _cli_tests)
    include("${_cli}")
  endforeach()
endif()

# Build-system tests compile things again; the sanitizer configuration skips them.
if(PROXEMICS_SANITIZE)
  return()
endif()

# ---- Every public header compiles on its own.
file(GLOB_RECURSE _headers CONFIGURE_DEPENDS RELATIVE "${PROJECT_SOURCE_DIR}/include"
     "${PROJECT_SOURCE_DIR}/include/proxemics/*.hpp")
set(_header_sources "")
foreach(_h IN LISTS _headers)
  if(_h MATCHES "^proxemics/ompl(/|\\.hpp$)" AND NOT PROXEMICS_HAVE_OMPL)
    continue()
  endif()
  if(_h MATCHES "^proxemics/io/" AND NOT PROXEMICS_HAVE_IO)
    continue()
  endif()
  string(MAKE_C_IDENTIFIER "${_h}" _id)
  set(_src "${CMAKE_CURRENT_BINARY_DIR}/standalone/${_id}.cpp")
  file(GENERATE OUTPUT "${_src}" CONTENT "#include <${_h}>\n#include <${_h}> // twice: include guards\n")
  list(APPEND _header_sources "${_src}")
endforeach()
add_library(proxemics_header_standalone OBJECT ${_header_sources})
target_link_libraries(proxemics_header_standalone PRIVATE proxemics::proxemics)
if(PROXEMICS_HAVE_OMPL)
  target_link_libraries(proxemics_header_standalone PRIVATE proxemics::ompl)
endif()
if(PROXEMICS_HAVE_IO)
  target_link_libraries(proxemics_header_standalone PRIVATE proxemics::io)
endif()
proxemics_strict(proxemics_header_standalone)
set_target_properties(proxemics_header_standalone PROPERTIES EXCLUDE_FROM_ALL ON)
# Two jobs: one source per header, so the target parallelizes (serially it was the longest test).
add_test(NAME "build: every public header compiles on its own"
  COMMAND "${CMAKE_COMMAND}" --build "${PROJECT_BINARY_DIR}" --target proxemics_header_standalone --parallel 2)
set_tests_properties("build: every public header compiles on its own" PROPERTIES RESOURCE_LOCK proxemics_build_tree)

# The sources are as .clang-format says (Debian's clang-format-14; skipped, with a notice, without it).
find_program(PROXEMICS_CLANG_FORMAT NAMES clang-format-14)
if(PROXEMICS_CLANG_FORMAT)
  add_test(NAME "style: every C++ source is formatted (.clang-format)"
    COMMAND "${CMAKE_COMMAND}" -DCLANG_FORMAT=${PROXEMICS_CLANG_FORMAT} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -P "${CMAKE_CURRENT_SOURCE_DIR}/style/format_check.cmake")
else()
  message(STATUS "proxemics: clang-format-14 not found, the style test is skipped")
endif()

# ---- The C++20 concepts: tests/concepts/*.cpp are static_assert-only files (models accepted,
# misuses rejected, each concept equal to its C++17 trait and usable as a constraint), compiled
# only when the build is C++20 or later (-DCMAKE_CXX_STANDARD=20; scripts/compilers.sh).
# Compiling them is the test.
add_custom_target(proxemics_compile_checks)
if(CMAKE_CXX_STANDARD AND NOT CMAKE_CXX_STANDARD LESS 20)
  file(GLOB _concept_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/concepts/*.cpp")
  add_library(proxemics_concept_tests OBJECT ${_concept_sources})
  target_link_libraries(proxemics_concept_tests PRIVATE proxemics::proxemics)
  proxemics_strict(proxemics_concept_tests)
  add_dependencies(proxemics_compile_checks proxemics_concept_tests)
endif()

add_subdirectory(fail)
add_subdirectory(consumer)
