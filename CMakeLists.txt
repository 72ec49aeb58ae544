cmake_minimum_required(VERSION 3.16...3.25)

# The version is defined once, in include/proxemics/version.hpp.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/proxemics/version.hpp" _proxemics_version_lines
     REGEX "#define PROXEMICS_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(_line IN LISTS _proxemics_version_lines)
  string(REGEX MATCH "PROXEMICS_VERSION_(MAJOR|MINOR|PATCH) ([0-9]+)" _m "${_line}")
  set(_proxemics_${CMAKE_MATCH_1} "${CMAKE_MATCH_2}")
endforeach()

project(proxemics
  VERSION ${_proxemics_MAJOR}.${_proxemics_MINOR}.${_proxemics_PATCH}
  DESCRIPTION "Learning proxemics for personalized human-robot social interaction"
  LANGUAGES CXX)

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(PROXEMICS_IS_TOP_LEVEL ON)
else()
  set(PROXEMICS_IS_TOP_LEVEL OFF)
endif()

option(PROXEMICS_BUILD_TESTS "Build the unit tests" ${PROXEMICS_IS_TOP_LEVEL})
option(PROXEMICS_BUILD_EXAMPLES "Build the example programs" ${PROXEMICS_IS_TOP_LEVEL})
option(PROXEMICS_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ${PROXEMICS_IS_TOP_LEVEL})
option(PROXEMICS_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(PROXEMICS_WERROR "Warnings are errors in tests, examples and benchmarks" ${PROXEMICS_IS_TOP_LEVEL})
option(PROXEMICS_BENCH_NATIVE "Build the benchmarks with -march=native" ON)
option(PROXEMICS_SANITIZE "Build tests and examples with -fsanitize=address,undefined" OFF)
option(PROXEMICS_LIBRARY_TESTS "With PROXEMICS_BUILD_TESTS: the library's unit tests (tests/<area>/, all but the OMPL adapter's tests/ompl/)" ON)
option(PROXEMICS_UNITY_TESTS "Compile each test executable's files in batches (a CMake unity build)" ON)
option(PROXEMICS_INSTALL "Generate the install rules" ON)
set(PROXEMICS_WITH_OMPL "AUTO" CACHE STRING "Build the optional OMPL component: AUTO, ON or OFF")
set(PROXEMICS_WITH_ROS "AUTO" CACHE STRING "Build the ROS 1 node in ros/ (top level only): AUTO, ON or OFF")
set(PROXEMICS_WITH_PYTHON "AUTO" CACHE STRING "Build the Python module in python/ (top level only): AUTO, ON or OFF")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# ---- The core: an INTERFACE target. No warning flags, no CMAKE_CXX_STANDARD here.
add_library(proxemics INTERFACE)
add_library(proxemics::proxemics ALIAS proxemics)
target_compile_features(proxemics INTERFACE cxx_std_17)
target_include_directories(proxemics INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(proxemics INTERFACE Eigen3::Eigen)

# ---- Optional components: proxemics_<name> (proxemics::<name>), the core and one dependency,
# installed in an export set of its own, so that the core config never needs the dependency.
function(proxemics_add_component name dependency)
  add_library(proxemics_${name} INTERFACE)
  add_library(proxemics::${name} ALIAS proxemics_${name})
  set_target_properties(proxemics_${name} PROPERTIES EXPORT_NAME ${name})
  target_link_libraries(proxemics_${name} INTERFACE proxemics ${dependency})
endfunction()
function(proxemics_install_component name export_set)
  install(TARGETS proxemics_${name} EXPORT ${export_set})
  install(EXPORT ${export_set} NAMESPACE proxemics:: DESTINATION ${PROXEMICS_CMAKE_DIR})
endfunction()

# ---- The optional OMPL component. Its absence never makes the core unavailable.
set(PROXEMICS_HAVE_OMPL OFF)
if(NOT PROXEMICS_WITH_OMPL STREQUAL "OFF")
  include(ProxemicsOmpl)
  proxemics_find_ompl(_proxemics_ompl_found)
  if(_proxemics_ompl_found)
    set(PROXEMICS_HAVE_OMPL ON)
    proxemics_add_component(ompl proxemics_ompl_dep::ompl)
  elseif(PROXEMICS_WITH_OMPL STREQUAL "ON")
    message(FATAL_ERROR "PROXEMICS_WITH_OMPL=ON but OMPL >= 1.5 was not found")
  endif()
endif()
# ---- The optional I/O component (scenario JSON, the personal memory, CSV grids, map_server maps;
# docs/formats.md). Needs nlohmann-json.
set(PROXEMICS_HAVE_IO OFF)
find_package(nlohmann_json 3.10 QUIET)
if(nlohmann_json_FOUND)
  set(PROXEMICS_HAVE_IO ON)
  proxemics_add_component(io nlohmann_json::nlohmann_json)
endif()
message(STATUS "proxemics ${PROJECT_VERSION}: OMPL component ${PROXEMICS_HAVE_OMPL}, I/O component ${PROXEMICS_HAVE_IO}")

# ---- Install and package config.
if(PROXEMICS_INSTALL)
  include(CMakePackageConfigHelpers)
  set(PROXEMICS_CMAKE_DIR "${CMAKE_INSTALL_DATADIR}/cmake/proxemics")
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS proxemics EXPORT proxemicsTargets)
  install(EXPORT proxemicsTargets NAMESPACE proxemics:: DESTINATION ${PROXEMICS_CMAKE_DIR})
  if(PROXEMICS_HAVE_IO)
    proxemics_install_component(io proxemicsIoTargets)
  endif()
  if(PROXEMICS_HAVE_OMPL)
    proxemics_install_component(ompl proxemicsOmplTargets)
  endif()
  configure_package_config_file(cmake/proxemicsConfig.cmake.in
    "${CMAKE_CURRENT_BINARY_DIR}/proxemicsConfig.cmake"
    INSTALL_DESTINATION ${PROXEMICS_CMAKE_DIR})
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/proxemicsConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/proxemicsConfig.cmake"
                "${CMAKE_CURRENT_BINARY_DIR}/proxemicsConfigVersion.cmake"
                cmake/ProxemicsOmpl.cmake
          DESTINATION ${PROXEMICS_CMAKE_DIR})
endif()

# ---- Tests, examples, benchmarks, fuzzers (top level by default).
if(PROXEMICS_BUILD_TESTS OR PROXEMICS_BUILD_EXAMPLES OR PROXEMICS_BUILD_BENCHMARKS OR PROXEMICS_BUILD_FUZZERS)
  include(ProxemicsWarnings)
endif()
if(PROXEMICS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PROXEMICS_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PROXEMICS_BUILD_BENCHMARKS)
  # The benchmarks are not part of `all` (the test command's build): `--target
  # proxemics_benchmarks` builds every one (CI's second tier, scripts/ci_tier2.sh), `--target
  # <name>` one of them.
  add_custom_target(proxemics_benchmarks)
  add_subdirectory(benchmarks)
endif()
if(PROXEMICS_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
# The ROS node (docs/ros.md): only with the tests, examples or benchmarks, and only when the ROS
# packages are found. The library and its package config never depend on ROS.
if(PROXEMICS_IS_TOP_LEVEL AND NOT PROXEMICS_WITH_ROS STREQUAL "OFF" AND
   (PROXEMICS_BUILD_TESTS OR PROXEMICS_BUILD_EXAMPLES OR PROXEMICS_BUILD_BENCHMARKS))
  add_subdirectory(ros)
  if(PROXEMICS_WITH_ROS STREQUAL "ON" AND NOT PROXEMICS_HAVE_ROS)
    message(FATAL_ERROR "PROXEMICS_WITH_ROS=ON but the ROS packages were not found")
  endif()
endif()
# The Python module (docs/python.md): when pybind11, Debian's Python 3 with numpy and nlohmann-json
# are found. In the sanitizer build (CI's second tier, scripts/ci_tier2.sh) its tests run with
# libasan preloaded into the interpreter. The library and its package config never depend on Python.
if(PROXEMICS_IS_TOP_LEVEL AND NOT PROXEMICS_WITH_PYTHON STREQUAL "OFF")
  add_subdirectory(python)
  if(PROXEMICS_WITH_PYTHON STREQUAL "ON" AND NOT PROXEMICS_HAVE_PYTHON)
    message(FATAL_ERROR "PROXEMICS_WITH_PYTHON=ON but pybind11, Python 3 with numpy or nlohmann-json was not found")
  endif()
endif()
