<?xml version="1.0"?>
<package format="2">
  <name>fusion_msgs</name>
  <version>0.1.0</version>
  <description>
    Messages and services of the multisensor fusion stack: the information contributions
    exchanged by the distributed Kalman nodes, the node estimates read by the best-estimate
    selector, the status of logical sensors, and the robot driver's measurements and
    board commands.
  </description>
  <maintainer email="maintainers@multisensor-fusion.org">Multisensor Fusion Maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
  <test_depend>roscpp</test_depend>
</package>
