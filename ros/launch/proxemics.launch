<!-- proxemics_node with its defaults spelled out (docs/ros.md lists every parameter).
     roslaunch proxemics_ros proxemics.launch people:=/people map:=/map
     (outside catkin: ROS_PACKAGE_PATH=<build>/ros/package, see docs/ros.md). -->
<launch>
  <arg name="people" default="people"/>            <!-- people_msgs/People in -->
  <arg name="map" default="map"/>                  <!-- nav_msgs/OccupancyGrid, static obstacles -->
  <arg name="robot_pose" default="robot_pose"/>    <!-- geometry_msgs/PoseStamped -->
  <arg name="amcl_pose" default="amcl_pose"/>      <!-- geometry_msgs/PoseWithCovarianceStamped -->
  <arg name="robot_frame" default=""/>             <!-- non-empty: the robot's position from tf -->
  <arg name="frame_id" default="map"/>
  <arg name="memory_file" default="$(env HOME)/.ros/proxemics_memory.json"/>

  <node pkg="proxemics_ros" type="proxemics_node" name="proxemics" output="screen">
    <remap from="people" to="$(arg people)"/>
    <remap from="map" to="$(arg map)"/>
    <remap from="robot_pose" to="$(arg robot_pose)"/>
    <remap from="amcl_pose" to="$(arg amcl_pose)"/>
    <param name="robot_frame" value="$(arg robot_frame)"/>
    <param name="frame_id" value="$(arg frame_id)"/>
    <param name="memory_file" value="$(arg memory_file)"/>
    <!-- the grid: 400 x 400 cells of 5 cm, lower-left corner at (-10, -10) -->
    <param name="resolution" value="0.05"/>
    <param name="width" value="400"/>
    <param name="height" value="400"/>
    <param name="origin_x" value="-10.0"/>
    <param name="origin_y" value="-10.0"/>
    <param name="publish_rate" value="1.0"/>
    <!-- time: people leave after person_timeout [s] without a message; tf lookups may use the
         latest transform within transform_tolerance [s] of a stamp -->
    <param name="person_timeout" value="2.0"/>
    <param name="transform_tolerance" value="0.2"/>
    <param name="people_queue" value="10"/>
    <!-- the field (Eq. 1, 2, 4): A, sigma_f0 [m], gamma_f [s/m], sum or max -->
    <param name="amplitude" value="1.0"/>
    <param name="sigma_f0" value="0.5"/>
    <param name="gamma_f" value="1.0"/>
    <param name="combination" value="sum"/>
    <param name="lethal_value" value="1.0"/>
    <param name="cutoff_epsilon" type="double" value="0.000001"/>
    <!-- people nobody described: r_i = 1 is a stranger, 0 familiar (Eq. 7) -->
    <param name="default_gender" value="male"/>
    <param name="default_relationship" value="1.0"/>
    <!-- approaching: a trial's distance and goals are re-evaluated when the robot's distance to
         the person changes by reevaluate_distance [m]; the memory is saved save_delay [s] after
         a change, off the callback thread, and always at shutdown -->
    <param name="reevaluate_distance" value="0.05"/>
    <param name="save_delay" value="1.0"/>
    <!-- planning (make_plan) -->
    <param name="plan_step" value="0.25"/>
    <param name="plan_goal_tolerance" value="0.2"/>
    <param name="plan_max_iterations" value="50000"/>
    <param name="plan_max_time" value="2.0"/>
    <param name="robot_radius" value="0.15"/>
    <param name="occupied_threshold" value="65"/>
    <param name="unknown_is_obstacle" value="true"/>
    <!-- per-person attributes, by id (the people_msgs name):
    <rosparam param="people">{alice: {gender: female, relationship: 0.9}}</rosparam> -->
  </node>
</launch>
