<!-- da_bsp_planner on a real Pioneer (P3-DX/P3-AT) with a 2D laser. RosAria by default; for p2os set
     driver:=p2os. The laser is mounted by a static transform base_link -> laser_frame. -->
<launch>
  <arg name="driver" default="rosaria"/>          <!-- rosaria or p2os -->
  <arg name="world" default=""/>                   <!-- the building's world YAML (required) -->
  <arg name="initial_belief" default="$(find da_bsp_planner)/config/no_initial_belief.yaml"/>
  <arg name="policy" default="da"/>
  <arg name="scan" default="scan"/>
  <arg name="laser_frame" default="laser"/>        <!-- e.g. the SICK's "laser" or a Hokuyo's "laser_link" -->
  <arg name="laser_x" default="0.16"/>             <!-- [m] P3-DX's SICK LMS200 mount -->
  <arg name="laser_y" default="0.0"/>
  <arg name="laser_z" default="0.30"/>
  <arg name="laser_yaw" default="0.0"/>            <!-- [rad] -->
  <arg name="base_frame" default="base_link"/>
  <arg name="odom_frame" default="odom"/>

  <!-- Topics of the two drivers: RosAria publishes /RosAria/pose and reads /RosAria/cmd_vel; p2os uses
       /pose and /cmd_vel. -->
  <arg name="odom" default="$(eval '/RosAria/pose' if driver == 'rosaria' else '/pose')"/>
  <arg name="cmd_vel" default="$(eval '/RosAria/cmd_vel' if driver == 'rosaria' else '/cmd_vel')"/>

  <node pkg="tf2_ros" type="static_transform_publisher" name="laser_mount"
        args="$(arg laser_x) $(arg laser_y) $(arg laser_z) $(arg laser_yaw) 0 0 $(arg base_frame) $(arg laser_frame)"/>
  <include file="$(find da_bsp_planner)/launch/da_bsp_planner.launch">
    <arg name="scenario" value=""/>
    <arg name="world" value="$(arg world)"/>
    <arg name="initial_belief" value="$(arg initial_belief)"/>
    <arg name="policy" value="$(arg policy)"/>
    <arg name="scan" value="$(arg scan)"/>
    <arg name="odom" value="$(arg odom)"/>
    <arg name="odom_frame" value="$(arg odom_frame)"/>
    <arg name="base_frame" value="$(arg base_frame)"/>
  </include>
  <!-- The executive drives the primitives on the driver's cmd_vel; start it when wanted:
       rosrun da_bsp_planner plan_and_execute cmd_vel:=$(arg cmd_vel) odom:=$(arg odom) -->
</launch>
