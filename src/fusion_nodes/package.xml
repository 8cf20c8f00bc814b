<?xml version="1.0"?>
<package format="2">
  <name>fusion_nodes</name>
  <version>0.1.0</version>
  <description>
    ROS adapters of fusion_core: nodelets that run the distributed Kalman nodes, the
    best-estimate selector and the Bayesian occupancy map in one process with shared memory.
  </description>
  <maintainer email="maintainers@multisensor-fusion.org">Multisensor Fusion Maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>fusion_core</depend>
  <depend>fusion_msgs</depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>octomap_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>map_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>liboctomap-dev</depend>
  <depend>libopencv-dev</depend>
  <depend>diagnostic_updater</depend>
  <depend>tf2</depend>
  <depend>eigen</depend>
  <depend>robot_driver</depend>  <!-- the robot description (sonar topics) -->
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>yaml-cpp</depend>
  <depend>rosbag</depend>  <!-- the offline tool reads and writes bags -->
  <depend>tf2_msgs</depend>
  <test_depend>gtest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
    <fusion_nodes plugin="${prefix}/state_sensor_plugins.xml"/>
  </export>
</package>
