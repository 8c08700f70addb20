<!-- The DA-BSP node. Topics are relative: remap them, or push the node into a namespace.
     The world and start belief: a scenario (config/scenarios/<name>.yaml, four_floors by default), or
     world:= and initial_belief:= (a file of initial_components; empty: none) instead. -->
<launch>
  <arg name="world" default=""/>
  <arg name="scenario" default="$(eval '' if arg('world') else find('da_bsp_planner') + '/config/scenarios/four_floors.yaml')"/>
  <arg name="initial_belief" default=""/>
  <!-- or the topic of a map_server grid to wait for (AMCL's use_map_topic): one floor, no own `map` -->
  <arg name="map_topic" default=""/>
  <arg name="primitives" default="$(find da_bsp_planner)/config/primitives.yaml"/>
  <arg name="params" default="$(find da_bsp_planner)/config/da_bsp_planner.yaml"/>
  <arg name="policy" default="da"/>
  <arg name="scan" default="scan"/>
  <arg name="odom" default="odom"/>
  <arg name="odom_frame" default="odom"/>
  <arg name="base_frame" default="base_link"/>
  <!-- true with the package's simulator (or its bags): config/simulated_laser.yaml on top of params -->
  <arg name="simulated_laser" default="false"/>
  <!-- amcl_drop_in.launch names it amcl, so that a move_base launch's remaps and tools keep working -->
  <arg name="node_name" default="da_bsp_planner"/>

  <node pkg="da_bsp_planner" type="da_bsp_planner" name="$(arg node_name)" output="screen" required="true">
    <rosparam command="load" file="$(arg params)"/>
    <rosparam if="$(arg simulated_laser)" command="load" file="$(find da_bsp_planner)/config/simulated_laser.yaml"/>
    <param if="$(eval bool(arg('scenario')))" name="scenario" value="$(arg scenario)"/>
    <param if="$(eval bool(arg('world')))" name="world" value="$(arg world)"/>
    <param if="$(eval bool(arg('map_topic')))" name="map_topic" value="$(arg map_topic)"/>
    <rosparam if="$(eval bool(arg('initial_belief')))" command="load" file="$(arg initial_belief)"/>
    <param name="primitives" value="$(arg primitives)"/>
    <param name="policy" value="$(arg policy)"/>
    <param name="odom_frame" value="$(arg odom_frame)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <remap from="scan" to="$(arg scan)"/>
    <remap from="odom" to="$(arg odom)"/>
  </node>
</launch>
