# Benchmarks: every benchmarks/<name>.cpp becomes the program <name>, linked with Google Benchmark,
# outside `all`: `--target <name>`, or `--target proxemics_benchmarks` for every one (with the ROS
# node's, ros/bench/).
# The peers are optional and compiled in only when found, for comparison in the same binary:
#   fuzzylite (GPL; benchmarks only, never linked into the library) -> PROXEMICS_HAVE_FUZZYLITE
#   OMPL                                                             -> PROXEMICS_HAVE_OMPL
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: benchmarks are not built")
  return()
endif()
find_package(Threads REQUIRED)
find_path(PROXEMICS_FUZZYLITE_INCLUDE_DIR fl/Headers.h)
find_library(PROXEMICS_FUZZYLITE_LIBRARY fuzzylite)

file(GLOB _benchmarks CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(_src IN LISTS _benchmarks)
  get_filename_component(_name "${_src}" NAME_WE)
  add_executable(${_name} EXCLUDE_FROM_ALL "${_src}")
  add_dependencies(proxemics_benchmarks ${_name})
  target_link_libraries(${_name} PRIVATE proxemics::proxemics benchmark::benchmark Threads::Threads)
  if(TARGET proxemics::io)
    target_link_libraries(${_name} PRIVATE proxemics::io)
  endif()
  if(PROXEMICS_FUZZYLITE_INCLUDE_DIR AND PROXEMICS_FUZZYLITE_LIBRARY)
    target_include_directories(${_name} SYSTEM PRIVATE "${PROXEMICS_FUZZYLITE_INCLUDE_DIR}")
    target_link_libraries(${_name} PRIVATE "${PROXEMICS_FUZZYLITE_LIBRARY}")
    target_compile_definitions(${_name} PRIVATE PROXEMICS_HAVE_FUZZYLITE=1)
  endif()
  if(PROXEMICS_HAVE_OMPL)
    target_link_libraries(${_name} PRIVATE proxemics::ompl)
    target_compile_definitions(${_name} PRIVATE PROXEMICS_HAVE_OMPL=1)
  endif()
  if(PROXEMICS_BENCH_NATIVE)
    target_compile_options(${_name} PRIVATE -march=native)
  endif()
  target_compile_definitions(${_name} PRIVATE PROXEMICS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  proxemics_strict(${_name})
endforeach()
