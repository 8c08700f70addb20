<library path="lib/libda_bsp_rviz">
  <class name="da_bsp_planner/BeliefPanel" type="da_bsp_planner::BeliefPanel" base_class_type="rviz::Panel">
    <description>The da_bsp_planner belief: weight bars per component (floor, scene, sigma), the localization state,
      buttons for plan_action, global_localization and execute_step, and the last plan's scores.</description>
  </class>
</library>
