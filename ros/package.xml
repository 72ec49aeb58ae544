<?xml version="1.0"?>
<!-- Lets roslaunch find proxemics_node (ROS_PACKAGE_PATH, docs/ros.md); no catkin build. -->
<package format="2">
  <name>proxemics_ros</name>
  <version>0.1.0</version>
  <description>A ROS 1 node for the proxemics library: social costmap, personal-space markers,
    T-RRT plans and per-person learning.</description>
  <maintainer email="proxemics@example.org">proxemics</maintainer>
  <license>BSD-3-Clause</license>
  <depend>roscpp</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
</package>
