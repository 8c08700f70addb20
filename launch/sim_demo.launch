<!-- The closed loop in the simulated four-floor building: simulator, DA-BSP planner and executive.
     Headless by default (rviz:=true for the view); prints the true floor, the belief at each step and
     the steps taken. -->
<launch>
  <arg name="world" default="$(find da_bsp_planner)/config/worlds/four_floors.yaml"/>
  <arg name="true_floor" default="1"/>
  <arg name="policy" default="da"/>
  <arg name="rviz" default="false"/>
  <arg name="real_time_factor" default="3.0"/>
  <param name="/use_sim_time" value="true"/>

  <include file="$(find da_bsp_planner)/launch/aliased_world_sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="start_floor" value="$(arg true_floor)"/>
    <arg name="publish_clock" value="true"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
  </include>
  <include file="$(find da_bsp_planner)/launch/da_bsp_planner.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="policy" value="$(arg policy)"/>
  </include>
  <node pkg="da_bsp_planner" type="plan_and_execute" name="plan_and_execute" output="screen" required="true"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find da_bsp_planner)/rviz/da_bsp.rviz"/>
</launch>
