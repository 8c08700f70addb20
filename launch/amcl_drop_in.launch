<!-- DA-BSP where AMCL ran: the same topics, services and frames, so a move_base setup works unchanged.
     map_file: the map_server YAML (the file map_server serves; a map_server YAML is a one-floor world).
     Publishes amcl_pose (PoseWithCovarianceStamped, the mixture's spread in its covariance) and tf
     map -> odom; takes initialpose; serves global_localization and request_nomotion_update. With
     map_file its own grid goes to da_bsp_planner/map, so map_server keeps `map`; with use_map_topic
     it waits for map_server's grid and publishes none. Unlike AMCL it reads odometry from an
     Odometry topic (odom), not from tf. Parameters as AMCL's: docs/ros_api.md, "Coming from AMCL". -->
<launch>
  <!-- map_file, or use_map_topic:=true to wait for map_server's grid on /map (AMCL's use_map_topic) -->
  <arg name="map_file" default=""/>
  <arg name="use_map_topic" default="false"/>
  <arg name="scan" default="scan"/>
  <arg name="odom" default="odom"/>
  <arg name="odom_frame_id" default="odom"/>
  <arg name="base_frame_id" default="base_link"/>
  <arg name="params" default="$(find da_bsp_planner)/config/da_bsp_planner.yaml"/>
  <arg name="simulated_laser" default="false"/>
  <!-- AMCL's start pose and its defaults: with no initialpose the node starts there, as AMCL does, and
       publishes map->odom from the first scan -->
  <arg name="initial_pose_x" default="0.0"/>
  <arg name="initial_pose_y" default="0.0"/>
  <arg name="initial_pose_a" default="0.0"/>
  <arg name="initial_cov_xx" default="0.25"/>
  <arg name="initial_cov_yy" default="0.25"/>
  <arg name="initial_cov_aa" default="0.0685"/>
  <arg name="save_pose_rate" default="0.5"/>

  <remap from="pose" to="amcl_pose"/>
  <remap unless="$(arg use_map_topic)" from="map" to="da_bsp_planner/map"/>
  <include file="$(find da_bsp_planner)/launch/da_bsp_planner.launch">
    <arg name="scenario" value=""/>
    <arg name="world" value="$(arg map_file)"/>
    <arg if="$(arg use_map_topic)" name="map_topic" value="/map"/>
    <arg name="params" value="$(arg params)"/>
    <arg name="simulated_laser" value="$(arg simulated_laser)"/>
    <arg name="scan" value="$(arg scan)"/>
    <arg name="odom" value="$(arg odom)"/>
    <arg name="odom_frame" value="$(arg odom_frame_id)"/>
    <arg name="base_frame" value="$(arg base_frame_id)"/>
    <arg name="node_name" value="amcl"/>
  </include>
  <group ns="amcl">
    <param name="initial_pose_x" value="$(arg initial_pose_x)"/>
    <param name="initial_pose_y" value="$(arg initial_pose_y)"/>
    <param name="initial_pose_a" value="$(arg initial_pose_a)"/>
    <param name="initial_cov_xx" value="$(arg initial_cov_xx)"/>
    <param name="initial_cov_yy" value="$(arg initial_cov_yy)"/>
    <param name="initial_cov_aa" value="$(arg initial_cov_aa)"/>
    <param name="save_pose_rate" value="$(arg save_pose_rate)"/>
  </group>
</launch>
