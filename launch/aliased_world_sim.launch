<!-- The simulated aliased building: aliased_world_sim on a world YAML, or on a scenario
     (config/scenarios/<name>.yaml: its world, the robot at its true start `true_start`). -->
<launch>
  <arg name="scenario" default=""/>
  <arg name="true_start" default=""/>
  <arg name="world" default="$(eval '' if arg('scenario') else find('da_bsp_planner') + '/config/worlds/four_floors.yaml')"/>
  <arg name="start_x" default="2.0"/>
  <arg name="start_y" default="0.0"/>
  <arg name="start_yaw" default="0.0"/>
  <arg name="start_floor" default="0"/>
  <arg name="publish_clock" default="false"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="seed" default="1"/>

  <node pkg="da_bsp_planner" type="aliased_world_sim" name="aliased_world_sim" output="screen" required="true">
    <rosparam command="load" file="$(find da_bsp_planner)/config/aliased_world_sim.yaml"/>
    <param if="$(eval bool(arg('scenario')))" name="scenario" value="$(arg scenario)"/>
    <param if="$(eval bool(arg('scenario')))" name="true_start" value="$(arg true_start)"/>
    <param unless="$(eval bool(arg('scenario')))" name="world" value="$(arg world)"/>
    <param name="start_x" value="$(arg start_x)"/>
    <param name="start_y" value="$(arg start_y)"/>
    <param name="start_yaw" value="$(arg start_yaw)"/>
    <param name="start_floor" value="$(arg start_floor)"/>
    <param name="publish_clock" value="$(arg publish_clock)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>
