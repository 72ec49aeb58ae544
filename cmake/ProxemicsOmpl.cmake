# Finds OMPL >= 1.5 and wraps it in the imported target proxemics_ompl_dep::ompl.
#
# Debian's OMPL 1.5.2 exports variables only, and its OMPL_LIBRARIES names boost .so files
# (serialization, filesystem, system) that are not installed with libompl-dev. Linking
# libompl.so alone is enough: its own DT_NEEDED entries pull in the boost runtime libraries.
# Used both by the build tree and by the installed proxemicsConfig.cmake.
function(proxemics_find_ompl out_found)
  set(${out_found} FALSE PARENT_SCOPE)
  if(TARGET proxemics_ompl_dep::ompl)
    set(${out_found} TRUE PARENT_SCOPE)
    return()
  endif()
  find_package(ompl 1.5 QUIET)
  if(NOT ompl_FOUND AND NOT OMPL_FOUND)
    return()
  endif()
  if(OMPL_VERSION VERSION_LESS 1.5)
    return()
  endif()
  find_library(PROXEMICS_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIRS} ${OMPL_LIBRARY_DIR})
  if(NOT PROXEMICS_OMPL_LIBRARY)
    return()
  endif()
  add_library(proxemics_ompl_dep::ompl SHARED IMPORTED GLOBAL)
  set_target_properties(proxemics_ompl_dep::ompl PROPERTIES
    IMPORTED_LOCATION "${PROXEMICS_OMPL_LIBRARY}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}")
  set(${out_found} TRUE PARENT_SCOPE)
endfunction()
