<?xml version="1.0"?>
<package format="2">
  <name>fusion_bringup</name>
  <version>0.1.0</version>
  <description>
    Puts the stack together: owns the workspace's top-level launch/, rviz/ and test/ folders,
    installs the launch and rviz files, and registers the integration rostests.
  </description>
  <maintainer email="maintainers@multisensor-fusion.org">Multisensor Fusion Maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>fusion_msgs</exec_depend>
  <exec_depend>fusion_nodes</exec_depend>
  <exec_depend>robot_driver</exec_depend>
  <exec_depend>nodelet</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>robot_sim</exec_depend>
  <exec_depend>planner_quadtree</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <test_depend>rostest</test_depend>
</package>
