<?xml version="1.0"?>
<package format="2">
  <name>robot_sim</name>
  <version>0.1.0</version>
  <description>
    Simulator of the thesis robot, its sensors, its world and its faults: a 2-D world in
    map_server format with unmapped and moving obstacles and beacon emitters; the 65 x 65 cm
    differential-drive robot with wheel slip; encoders, dynamos, compass, beacons, sonar belt,
    turrets and cameras at their own rates with the thesis's noise figures; scheduled faults;
    ground truth and /clock at a chosen real-time factor. Feeds the driver's device emulators
    over pseudo-terminals or publishes the driver's topics itself.
  </description>
  <maintainer email="maintainers@multisensor-fusion.org">Multisensor Fusion Maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>robot_driver</depend>
  <depend>fusion_core</depend>
  <depend>fusion_msgs</depend>
  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>tf2_ros</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>geographiclib</depend>
  <exec_depend>rospy</exec_depend>
  <test_depend>gtest</test_depend>
</package>
