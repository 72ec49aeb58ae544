# libFuzzer targets (clang only): every tests/fuzz/<name>.cpp defining LLVMFuzzerTestOneInput
# becomes fuzz_<name>, built with -fsanitize=fuzzer,address,undefined. scripts/test.sh runs each
# for a bounded time; a crash, leak or sanitizer report fails the run.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PROXEMICS_BUILD_FUZZERS needs clang (configure with CMAKE_CXX_COMPILER=clang++-14)")
endif()
# The I/O component (proxemics::io) needs nlohmann_json.
find_package(nlohmann_json 3.10 REQUIRED)
file(GLOB _fuzzers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(_src IN LISTS _fuzzers)
  get_filename_component(_name "${_src}" NAME_WE)
  add_executable(fuzz_${_name} "${_src}")
  target_link_libraries(fuzz_${_name} PRIVATE proxemics::proxemics proxemics::io)
  target_compile_options(fuzz_${_name} PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
