cmake_minimum_required(VERSION 3.16)
project(da_bsp_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS
  diagnostic_msgs diagnostic_updater geometry_msgs message_filters message_generation nav_msgs pluginlib roscpp rosgraph_msgs rospy rviz sensor_msgs
  std_msgs std_srvs tf2 tf2_ros visualization_msgs)
find_package(Qt5 REQUIRED COMPONENTS Widgets)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2.0 REQUIRED)
find_package(octomap REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(ZLIB REQUIRED)

catkin_python_setup()

add_message_files(FILES GaussianComponent.msg GmmBelief.msg GroundTruth.msg PlanResult.msg PrimitiveScore.msg)
add_service_files(FILES PlanAction.srv Teleport.srv)
generate_messages(DEPENDENCIES geometry_msgs std_msgs)

# The shared data beside the repository, for the env hook (setup.bash exports DA_BSP_SHARED_DATA).
get_filename_component(DA_BSP_DEFAULT_SHARED_DATA "${${PROJECT_NAME}_REPO_ROOT}/../shared/data" ABSOLUTE)
catkin_add_env_hooks(50.${PROJECT_NAME} SHELLS sh DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/cmake/env-hooks)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES da_bsp_core da_bsp_paper da_bsp_ros
  CATKIN_DEPENDS diagnostic_msgs diagnostic_updater geometry_msgs message_filters message_runtime nav_msgs pluginlib roscpp rosgraph_msgs rospy rviz
                 sensor_msgs std_msgs std_srvs tf2 tf2_ros visualization_msgs
  DEPENDS CERES EIGEN3 OCTOMAP YAML_CPP ZLIB)

# The ROS layer's headers; the core's sources include none of them.
include_directories(SYSTEM ${catkin_INCLUDE_DIRS})

set(DA_BSP_WARNINGS -Wall -Wextra -Werror)
# The repository the workspace copy came from (make passes it); ../shared/data lies beside it.
set(${PROJECT_NAME}_REPO_ROOT "${CMAKE_CURRENT_SOURCE_DIR}" CACHE PATH "the repository of this package")

# ---- da_bsp_core: ROS-free (Eigen, Ceres, OctoMap only) ----
add_library(da_bsp_core
  src/core/belief/belief_io.cpp
  src/core/belief/gmm.cpp
  src/core/belief/gmm_samples.cpp
  src/core/belief/pose_report.cpp
  src/core/common/gaussian.cpp
  src/core/common/laser_scan.cpp
  src/core/common/polygon.cpp
  src/core/common/se2.cpp
  src/core/common/state_space.cpp
  src/core/common/validation.cpp
  src/core/inference/association.cpp
  src/core/inference/belief_tracker.cpp
  src/core/inference/input_checks.cpp
  src/core/inference/mount_check.cpp
  src/core/inference/odometry_buffer.cpp
  src/core/inference/recent_scans.cpp
  src/core/inference/scan_pairing.cpp
  src/core/inference/track_report.cpp
  src/core/laser/aliasing_map.cpp
  src/core/laser/beam_model.cpp
  src/core/laser/beam_set.cpp
  src/core/laser/global_search.cpp
  src/core/laser/laser_model.cpp
  src/core/laser/loose_direction.cpp
  src/core/laser/scan_cost.cpp
  src/core/laser/scan_matcher.cpp
  src/core/models/event_likelihood.cpp
  src/core/models/motion_model.cpp
  src/core/models/primitive.cpp
  src/core/models/se2_motion_model.cpp
  src/core/planning/cost.cpp
  src/core/planning/plan_request.cpp
  src/core/planning/planner.cpp
  src/core/planning/viewpoints.cpp
  src/core/sim/diff_drive_sim.cpp
  src/core/sim/map_mismatch.cpp
  src/core/sim/scenario.cpp
  src/core/world/distance_field.cpp
  src/core/world/map_io.cpp
  src/core/world/occupancy_map.cpp
  src/core/world/raycaster.cpp
  src/core/world/scene_events.cpp
  src/core/world/world.cpp)
target_include_directories(da_bsp_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_include_directories(da_bsp_core SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(da_bsp_core PUBLIC Eigen3::Eigen Ceres::ceres PRIVATE ${OCTOMAP_LIBRARIES} yaml-cpp)

# ---- da_bsp_paper: the paper's examples and evaluation, the calibration trials and the log readers;
# tools and tests use it, the node does not ----
add_library(da_bsp_paper
  src/paper/abstract_example.cpp
  src/paper/active_localization.cpp
  src/paper/calibration.cpp
  src/paper/calibration_trials.cpp
  src/paper/carmen_log.cpp
  src/paper/carmen_odometry.cpp
  src/paper/evaluation.cpp
  src/paper/linear_gaussian_model.cpp
  src/paper/linear_motion_model.cpp
  src/paper/range_bearing_model.cpp
  src/paper/scan_map_builder.cpp
  src/paper/stripe_events.cpp
  src/paper/whole_run.cpp)
target_link_libraries(da_bsp_paper PUBLIC da_bsp_core PRIVATE yaml-cpp ZLIB::ZLIB)
# The core never reads errno after a math call; without this flag GCC keeps a branch and a call behind
# every sqrt, which stops its hot loops from vectorising (the results are the same to the bit).
target_compile_options(da_bsp_core PRIVATE ${DA_BSP_WARNINGS} -fno-math-errno)
target_compile_options(da_bsp_paper PRIVATE ${DA_BSP_WARNINGS})
set_target_properties(da_bsp_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ---- da_bsp_ros: the ROS layer (conversions, params, node classes) ----
add_library(da_bsp_ros
  src/ros/aliased_world_sim_node.cpp
  src/ros/amcl_params.cpp
  src/ros/belief_publisher.cpp
  src/ros/da_bsp_planner_node.cpp
  src/ros/laser_source.cpp
  src/ros/map_publisher.cpp
  src/ros/markers.cpp
  src/ros/msg_conversion.cpp
  src/ros/node_diagnostics.cpp
  src/ros/node_options.cpp
  src/ros/params.cpp
  src/ros/plan_service.cpp
  src/ros/sensor_bridge.cpp
  src/ros/tf_bridge.cpp)
target_include_directories(da_bsp_ros PUBLIC include)
target_link_libraries(da_bsp_ros PUBLIC da_bsp_core ${catkin_LIBRARIES} yaml-cpp)
target_compile_options(da_bsp_ros PRIVATE ${DA_BSP_WARNINGS})
add_dependencies(da_bsp_ros ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})

# ---- nodes: thin mains ----
add_executable(aliased_world_sim src/nodes/aliased_world_sim_main.cpp)
target_link_libraries(aliased_world_sim PRIVATE da_bsp_ros)
target_compile_options(aliased_world_sim PRIVATE ${DA_BSP_WARNINGS})

add_executable(${PROJECT_NAME}_node src/nodes/da_bsp_planner_main.cpp)
set_target_properties(${PROJECT_NAME}_node PROPERTIES OUTPUT_NAME ${PROJECT_NAME})
target_link_libraries(${PROJECT_NAME}_node PRIVATE da_bsp_ros)
target_compile_options(${PROJECT_NAME}_node PRIVATE ${DA_BSP_WARNINGS})

# ---- the RViz panel (a plugin: rviz loads it through rviz_plugins.xml, nothing links it) ----
add_library(da_bsp_rviz src/rviz/belief_panel.cpp)
set_target_properties(da_bsp_rviz PROPERTIES AUTOMOC ON)
target_link_libraries(da_bsp_rviz PRIVATE ${catkin_LIBRARIES} Qt5::Widgets)
target_compile_options(da_bsp_rviz PRIVATE ${DA_BSP_WARNINGS})
add_dependencies(da_bsp_rviz ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})

# ---- offline tools ----
add_executable(abstract_example src/tools/abstract_example_main.cpp)
target_link_libraries(abstract_example PRIVATE da_bsp_paper)
target_compile_options(abstract_example PRIVATE ${DA_BSP_WARNINGS})

add_executable(evaluate src/tools/evaluate_main.cpp)
target_link_libraries(evaluate PRIVATE da_bsp_paper)
target_compile_options(evaluate PRIVATE ${DA_BSP_WARNINGS})

add_executable(aliasing_map src/tools/aliasing_map_main.cpp)
target_link_libraries(aliasing_map PRIVATE da_bsp_core)
target_compile_options(aliasing_map PRIVATE ${DA_BSP_WARNINGS})

add_executable(active_loc src/tools/active_loc_main.cpp)
target_link_libraries(active_loc PRIVATE da_bsp_paper)
target_compile_options(active_loc PRIVATE ${DA_BSP_WARNINGS})

add_executable(calibrate src/tools/calibrate_main.cpp)
target_link_libraries(calibrate PRIVATE da_bsp_paper)
target_compile_options(calibrate PRIVATE ${DA_BSP_WARNINGS})

add_executable(realdata src/tools/realdata_main.cpp)
target_link_libraries(realdata PRIVATE da_bsp_paper)
target_compile_options(realdata PRIVATE ${DA_BSP_WARNINGS})

add_executable(make_octomap src/tools/make_octomap_main.cpp)
target_link_libraries(make_octomap PRIVATE da_bsp_core)
target_compile_options(make_octomap PRIVATE ${DA_BSP_WARNINGS})

# ---- install ----
install(TARGETS da_bsp_core da_bsp_paper da_bsp_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS abstract_example active_loc aliased_world_sim aliasing_map calibrate ${PROJECT_NAME}_node evaluate make_octomap realdata RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS da_bsp_rviz LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(FILES rviz_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
catkin_install_python(PROGRAMS scripts/bag_to_carmen scripts/grade_run scripts/plot_calibration scripts/make_worlds scripts/plan_and_execute scripts/plot_abstract_example
  scripts/evaluate_live scripts/plot_active_localization scripts/plot_evaluation scripts/plot_mixture scripts/plot_realdata scripts/record_bags
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# Not installed: the rostests' nodes (rostest runs them from the package's test/rostest), the
# benchmarks and scripts/install_deps.sh (the repository's tools; make runs it with bash).

# ---- tests (gtest, no ROS master) ----
if(CATKIN_ENABLE_TESTING)
  # One gtest binary per area of the core (test/unit/<area>), plus the ROS layer's conversions.
  function(da_bsp_gtest name)
    catkin_add_gtest(${name} ${ARGN})
    if(TARGET ${name})
      target_link_libraries(${name} da_bsp_paper gtest_main yaml-cpp)
      target_include_directories(${name} PRIVATE test/unit)
      # Tests read ../shared/data beside the repository (CI has the same folder); those that need it
      # skip, saying so, when it is absent.
      target_compile_definitions(${name} PRIVATE
        DA_BSP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
        DA_BSP_SHARED_DATA="${${PROJECT_NAME}_REPO_ROOT}/../shared/data")
      target_compile_options(${name} PRIVATE ${DA_BSP_WARNINGS})
    endif()
  endfunction()
  da_bsp_gtest(test_common test/unit/common/test_se2.cpp test/unit/common/test_gaussian.cpp)
  da_bsp_gtest(test_belief test/unit/belief/test_gmm.cpp test/unit/belief/test_pose_report.cpp)
  da_bsp_gtest(test_inference test/unit/inference/test_association.cpp test/unit/inference/test_property.cpp test/unit/inference/test_belief_tracker.cpp test/unit/inference/test_bad_input.cpp
  test/unit/inference/test_odometry_buffer.cpp test/unit/inference/test_scan_pairing.cpp test/unit/inference/test_mount_check.cpp)
  da_bsp_gtest(test_laser test/unit/laser/test_aliasing_map.cpp test/unit/laser/test_ceres_residuals.cpp test/unit/laser/test_scan_matcher.cpp test/unit/laser/test_laser_association.cpp test/unit/laser/test_laser_bad_input.cpp test/unit/laser/test_global_search.cpp
    test/unit/laser/test_bucket_queue.cpp)
  da_bsp_gtest(test_world test/unit/world/test_world.cpp test/unit/world/test_map_io.cpp test/unit/world/test_raycaster.cpp)
  da_bsp_gtest(test_planning test/unit/planning/test_cost_planner.cpp test/unit/planning/test_plan_request.cpp
               test/unit/planning/test_viewpoints.cpp)
  da_bsp_gtest(test_sim test/unit/sim/test_diff_drive_sim.cpp test/unit/sim/test_scenario.cpp test/unit/sim/test_map_mismatch.cpp)
  da_bsp_gtest(test_paper test/unit/paper/test_abstract_example.cpp test/unit/paper/test_calibration.cpp test/unit/paper/test_carmen_odometry.cpp test/unit/paper/test_evaluation.cpp test/unit/paper/test_intel_log.cpp test/unit/paper/test_paper_worlds.cpp test/unit/paper/test_whole_run.cpp)
  da_bsp_gtest(test_config test/unit/config/test_config_defaults.cpp test/unit/config/test_options.cpp)
  da_bsp_gtest(test_ros test/unit/ros/test_msg_conversion.cpp test/unit/ros/test_node_diagnostics.cpp)
  if(TARGET test_ros)
    target_link_libraries(test_ros da_bsp_ros)
  endif()
endif()

# ---- rostests (a ROS master per test, started by rostest) ----
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch)
  add_rostest(test/rostest/amcl_drop_in.test)
  add_rostest(test/rostest/amcl_map_topic.test)
  add_rostest(test/rostest/bags.test)
  add_rostest(test/rostest/calibration.test)
  add_rostest(test/rostest/closed_loop.test)
  add_rostest(test/rostest/execute_step.test)
  add_rostest(test/rostest/kidnap_bag.test)
  add_rostest(test/rostest/look_alike_kidnap.test)
  add_rostest(test/rostest/olin_global.test)
  add_rostest(test/rostest/bad_input.test)
  add_rostest(test/rostest/planner_bag.test)
  add_rostest(test/rostest/planner_live.test)
  add_rostest(test/rostest/real_bag.test)
  add_rostest(test/rostest/wean_bag.test)
  add_rostest(test/rostest/sim.test)
  add_rostest(test/rostest/two_corridors_da.test)
  add_rostest(test/rostest/two_corridors_point.test)
  add_rostest(test/rostest/two_rooms.test ARGS policy:=da expect:=found max_steps:=2)
  add_rostest(test/rostest/two_rooms.test ARGS policy:=ml expect:=confident_wrong max_steps:=0)
endif()

# ---- benchmarks (make bench; they measure and never fail on time) ----
if(CATKIN_ENABLE_TESTING)
  find_package(benchmark REQUIRED)
  # The benchmarks run from the devel space (make bench); they are not installed (every other
  # target is, and check_install runs the installed node).
  #catkin_lint: ignore uninstalled_target
  add_executable(bench_core test/benchmarks/bench_core.cpp)
  target_link_libraries(bench_core PRIVATE da_bsp_paper benchmark::benchmark)
  target_compile_options(bench_core PRIVATE ${DA_BSP_WARNINGS})
  add_executable(bench_laser test/benchmarks/bench_laser.cpp)
  target_link_libraries(bench_laser PRIVATE da_bsp_paper benchmark::benchmark)
  target_compile_options(bench_laser PRIVATE ${DA_BSP_WARNINGS})
  target_compile_definitions(bench_laser PRIVATE DA_BSP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
