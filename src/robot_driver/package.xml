<?xml version="1.0"?>
<package format="2">
  <name>robot_driver</name>
  <version>0.1.0</version>
  <description>
    Driver of the thesis robot's boards: HCTL-2020 wheel-encoder counters and dynamos, the
    Azimuth 314AC NMEA 0183 compass, the 12-sonar belt and the two triaural turrets, and the
    ultrasonic beacons; with a byte-exact emulator of every board for tests and simulation.
  </description>
  <maintainer email="maintainers@multisensor-fusion.org">Multisensor Fusion Maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>fusion_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>tf2_ros</depend>
  <depend>boost</depend>
  <depend>yaml-cpp</depend>
  <exec_depend>robot_state_publisher</exec_depend>  <!-- launch/robot_state.launch -->
  <exec_depend>python3-yaml</exec_depend>  <!-- scripts/robot_urdf.py -->
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>python3-nmea2</test_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
