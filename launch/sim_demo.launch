<!-- The closed loop in a simulated building (four_floors by default): simulator, DA-BSP planner and executive.
     Headless by default (rviz:=true for the view); prints the true floor, the belief at each step and
     the steps taken. -->
<launch>
  <!-- The situation: a scenario of config/scenarios (world, start belief, true starts) and the true
       start the robot is at. -->
  <arg name="scenario" default="$(find da_bsp_planner)/config/scenarios/four_floors.yaml"/>
  <arg name="true_start" default="floor2"/>
  <arg name="seed" default="1"/>
  <arg name="outcome_file" default=""/>
  <arg name="policy" default="da"/>
  <arg name="rviz" default="false"/>
  <!-- interactive:=true: no closed loop and no grading; each call of execute_step (RViz's BeliefPanel,
       "Execute best") plans and drives one primitive. -->
  <arg name="interactive" default="false"/>
  <!-- four_floors.rviz stacks the four floors (map/floor1..4); da_bsp.rviz shows `map`, any world's. -->
  <arg name="rviz_config" default="$(eval find('da_bsp_planner') + '/rviz/' + ('four_floors.rviz' if arg('scenario').endswith('four_floors.yaml') else 'da_bsp.rviz'))"/>
  <arg name="real_time_factor" default="3.0"/>
  <param name="/use_sim_time" value="true"/>

  <include file="$(find da_bsp_planner)/launch/aliased_world_sim.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="true_start" value="$(arg true_start)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="publish_clock" value="true"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
  </include>
  <include file="$(find da_bsp_planner)/launch/da_bsp_planner.launch">
    <arg name="simulated_laser" value="true"/>
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="policy" value="$(arg policy)"/>
  </include>
  <node pkg="da_bsp_planner" type="plan_and_execute" name="plan_and_execute" output="screen">
    <param name="on_request" value="$(arg interactive)"/>
  </node>
  <!-- Grades the run against the simulator's ground truth and ends the launch. -->
  <node unless="$(arg interactive)" pkg="da_bsp_planner" type="grade_run" name="grade_run" output="screen" required="true">
    <param name="outcome_file" value="$(arg outcome_file)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
