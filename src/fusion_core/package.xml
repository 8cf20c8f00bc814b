<?xml version="1.0"?>
<package format="2">
  <name>fusion_core</name>
  <version>0.1.0</version>
  <description>
    The algorithms of the fusion stack as a plain C++17 library with Eigen and no ROS
    dependency: the distributed, asynchronous, validated extended Kalman filter for the
    robot's state (thesis chapter 3) and the Bayesian-network occupancy map with forgetting
    for its environment (thesis chapter 4).
  </description>
  <maintainer email="maintainers@multisensor-fusion.org">Multisensor Fusion Maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>liboctomap-dev</depend>
  <depend>libopencv-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>geographiclib</depend>
  <test_depend>gtest</test_depend>
  <test_depend>benchmark</test_depend>

  <export>
    <build_type>catkin</build_type>
  </export>
</package>
