# Example programs: every examples/<name>.cpp becomes the program <name>, built against the
# package the way a user builds (proxemics::proxemics and proxemics::io, plus stb for PNG output).
# examples/ompl/<name>.cpp are built only when the OMPL component is available.
find_package(nlohmann_json 3.10 REQUIRED)
find_path(PROXEMICS_STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb)
find_package(Threads REQUIRED)

# What every example's compile needs (a program, or an object library that programs share).
function(proxemics_example_settings target)
  target_link_libraries(${target} PRIVATE proxemics::proxemics proxemics::io Threads::Threads)
  if(PROXEMICS_STB_INCLUDE_DIR)
    target_include_directories(${target} SYSTEM PRIVATE "${PROXEMICS_STB_INCLUDE_DIR}")
    target_compile_definitions(${target} PRIVATE PROXEMICS_HAVE_STB=1)
  endif()
  target_compile_definitions(${target} PRIVATE PROXEMICS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  proxemics_strict(${target})
endfunction()

function(proxemics_add_example src)
  get_filename_component(_name "${src}" NAME_WE)
  add_executable(${_name} "${src}")
  proxemics_example_settings(${_name})
  foreach(_extra IN LISTS ARGN)
    target_link_libraries(${_name} PRIVATE ${_extra})
  endforeach()
endfunction()

# table2 and table3 differ only in their default scenarios: their program (common/tables.cpp,
# the experiment over the relationship model and T-RRT legs) is compiled once, not once each.
add_library(proxemics_example_tables OBJECT common/tables.cpp)
proxemics_example_settings(proxemics_example_tables)

file(GLOB _examples CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(_src IN LISTS _examples)
  proxemics_add_example("${_src}")
endforeach()
target_link_libraries(table2 PRIVATE proxemics_example_tables)
target_link_libraries(table3 PRIVATE proxemics_example_tables)
if(PROXEMICS_HAVE_OMPL)
  file(GLOB _ompl_examples CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ompl/*.cpp")
  foreach(_src IN LISTS _ompl_examples)
    proxemics_add_example("${_src}" proxemics::ompl)
  endforeach()
endif()
