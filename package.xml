<?xml version="1.0"?>
<package format="3">
  <name>da_bsp_planner</name>
  <version>0.1.0</version>
  <description>
    Data-association aware belief space planning (DA-BSP) for robots in perceptually aliased buildings:
    a Gaussian-mixture belief updated by DA-aware inference, and a planner that scores motion
    primitives by the expected cost of the posterior mixture, ambiguity included.
  </description>
  <maintainer email="maintainers@da-bsp-planner.invalid">da_bsp_planner maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <!-- The method's home (the paper's lab); the package has no public repository yet. -->
  <url type="website">http://vindelman.net.technion.ac.il</url>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>rospy</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>message_filters</depend>
  <depend>nav_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>eigen</depend>
  <depend>libceres-dev</depend>
  <depend>octomap</depend>
  <depend>yaml-cpp</depend>
  <depend>zlib</depend>

  <depend>rviz</depend>
  <depend>pluginlib</depend>
  <depend>qtbase5-dev</depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>roslaunch</exec_depend>

  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <exec_depend>rosbag</exec_depend>
  <test_depend>gtest</test_depend>
  <test_depend>benchmark</test_depend>

  <export>
    <rviz plugin="${prefix}/rviz_plugins.xml"/>
  </export>
</package>
