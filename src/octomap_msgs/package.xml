<?xml version="1.0"?>
<package format="2">
  <name>octomap_msgs</name>
  <version>0.3.5</version>
  <description>
    The octomap_msgs messages and services (Octomap, OctomapWithPose, GetOctomap,
    BoundingBoxQuery) with the upstream definitions, so that their md5 sums match and
    OctoMap-aware tools (rviz plugins, octomap_server clients) read what this stack publishes.
    Debian ships the OctoMap library but not this ROS package; this copy stands in for it.
    Also the upstream-compatible header octomap_msgs/conversions.h.
  </description>
  <maintainer email="maintainers@multisensor-fusion.org">Multisensor Fusion Maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>liboctomap-dev</depend>
  <exec_depend>message_runtime</exec_depend>
  <test_depend>roscpp</test_depend>
</package>
