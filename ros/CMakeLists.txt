# The ROS 1 node (docs/ros.md). Built only when Debian's ROS packages are found: roscpp through
# pkg-config and the message headers under /usr/include (outside a catkin workspace
# find_package(nav_msgs) fails, its config asks catkin for a package.xml). The library itself
# never sees ROS. Our messages (people_msgs layout, proxemics_msgs/Feedback) are generated with
# Debian's gencpp.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(PROXEMICS_ROSCPP QUIET IMPORTED_TARGET roscpp)
  # tf2: people, poses and plan requests in any frame tf can transform into ~frame_id.
  pkg_check_modules(PROXEMICS_TF2 QUIET IMPORTED_TARGET tf2_ros tf2_geometry_msgs)
endif()
find_path(PROXEMICS_ROS_NAV_MSGS nav_msgs/GetPlan.h)
find_path(PROXEMICS_ROS_MARKERS visualization_msgs/MarkerArray.h)
find_program(PROXEMICS_GENCPP gen_cpp.py PATHS /usr/lib/gencpp NO_DEFAULT_PATH)
find_path(PROXEMICS_GENCPP_TEMPLATES msg.h.template PATHS /usr/share/gencpp NO_DEFAULT_PATH)
find_path(PROXEMICS_ROS_GEOMETRY_MSGS Point.msg PATHS /usr/share/geometry_msgs/msg NO_DEFAULT_PATH)
find_path(PROXEMICS_ROS_STD_MSGS Header.msg PATHS /usr/share/std_msgs/msg NO_DEFAULT_PATH)
find_program(PROXEMICS_ROSMASTER rosmaster)
find_package(nlohmann_json 3.10 QUIET)  # the memory file
find_program(PROXEMICS_ROS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(_missing "")
foreach(_v PROXEMICS_ROSCPP_FOUND PROXEMICS_TF2_FOUND PROXEMICS_ROS_NAV_MSGS PROXEMICS_ROS_MARKERS PROXEMICS_GENCPP
           PROXEMICS_GENCPP_TEMPLATES PROXEMICS_ROS_GEOMETRY_MSGS PROXEMICS_ROS_STD_MSGS PROXEMICS_ROS_PYTHON
           nlohmann_json_FOUND)
  if(NOT ${_v})
    list(APPEND _missing ${_v})
  endif()
endforeach()
if(_missing)
  message(STATUS "proxemics: ROS node not built (missing: ${_missing}; scripts/deps.sh lists the Debian packages)")
  set(PROXEMICS_HAVE_ROS OFF PARENT_SCOPE)
  return()
endif()
set(PROXEMICS_HAVE_ROS ON PARENT_SCOPE)
message(STATUS "proxemics: ROS node proxemics_node is built")

# ---- Messages and services: ros/{msg,srv}/<package>/<Name>.{msg,srv} ->
# <build>/ros/msg_gen/<package>/<Name>.h (a service also gives <Name>Request.h, <Name>Response.h)
set(_gen_dir "${CMAKE_CURRENT_BINARY_DIR}/msg_gen")
set(_msg_headers "")
foreach(_pkg people_msgs proxemics_msgs)
  file(GLOB _msgs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/msg/${_pkg}/*.msg")
  file(GLOB _srvs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/srv/${_pkg}/*.srv")
  foreach(_msg IN LISTS _msgs _srvs)
    get_filename_component(_name "${_msg}" NAME_WE)
    set(_out "${_gen_dir}/${_pkg}/${_name}.h")
    if(_msg MATCHES "[.]srv$")
      list(APPEND _out "${_gen_dir}/${_pkg}/${_name}Request.h" "${_gen_dir}/${_pkg}/${_name}Response.h")
    endif()
    add_custom_command(OUTPUT ${_out}
      COMMAND "${PROXEMICS_ROS_PYTHON}" "${PROXEMICS_GENCPP}" "${_msg}"
        -I${_pkg}:${CMAKE_CURRENT_SOURCE_DIR}/msg/${_pkg}
        -Ipeople_msgs:${CMAKE_CURRENT_SOURCE_DIR}/msg/people_msgs
        -Igeometry_msgs:${PROXEMICS_ROS_GEOMETRY_MSGS} -Istd_msgs:${PROXEMICS_ROS_STD_MSGS}
        -p ${_pkg} -o "${_gen_dir}/${_pkg}" -e "${PROXEMICS_GENCPP_TEMPLATES}"
      DEPENDS "${_msg}" ${_msgs}
      COMMENT "gencpp ${_pkg}/${_name}" VERBATIM)
    list(APPEND _msg_headers ${_out})
  endforeach()
endforeach()
add_custom_target(proxemics_ros_messages DEPENDS ${_msg_headers})

# What the node, its tests and its benchmark share: the library, roscpp, the messages.
add_library(proxemics_ros_common INTERFACE)
target_include_directories(proxemics_ros_common SYSTEM INTERFACE "${_gen_dir}")
target_include_directories(proxemics_ros_common INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")
find_package(Threads REQUIRED)  # the planning and saving threads
target_link_libraries(proxemics_ros_common INTERFACE proxemics::proxemics PkgConfig::PROXEMICS_ROSCPP
  PkgConfig::PROXEMICS_TF2 nlohmann_json::nlohmann_json Threads::Threads)
function(proxemics_ros_program target)
  target_link_libraries(${target} PRIVATE proxemics_ros_common)
  add_dependencies(${target} proxemics_ros_messages)
  proxemics_strict(${target})
endfunction()

add_executable(proxemics_node src/proxemics_node.cpp)
proxemics_ros_program(proxemics_node)
# roslaunch finds the node by package (package.xml) in ROS_PACKAGE_PATH: a package directory
# in the build tree holds package.xml and the launch file next to the executable.
set(_pkg_dir "${CMAKE_CURRENT_BINARY_DIR}/package/proxemics_ros")
# The worked example of docs/ros.md: a behaviour that approaches a person.
add_executable(proxemics_approach src/approach_person.cpp)
proxemics_ros_program(proxemics_approach)
set_target_properties(proxemics_node proxemics_approach PROPERTIES RUNTIME_OUTPUT_DIRECTORY
  "${_pkg_dir}")
configure_file(package.xml "${_pkg_dir}/package.xml" COPYONLY)
configure_file(launch/proxemics.launch "${_pkg_dir}/launch/proxemics.launch" COPYONLY)

if(PROXEMICS_BUILD_TESTS)
  add_subdirectory(test)
endif()
if(PROXEMICS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
