<?xml version="1.0"?>
<package format="2">
  <name>planner_quadtree</name>
  <version>0.1.0</version>
  <description>
    Path planning and motor control of the thesis (5.3.2-5.3.4): a quadtree of the occupancy
    map, a visibility roadmap over the convex corners of its occupied cells, Dijkstra and A*,
    local replanning around new obstacles, the navigator, and the tracking law of the
    differential drive.
  </description>
  <maintainer email="maintainers@multisensor-fusion.org">Multisensor Fusion Maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
  <test_depend>benchmark</test_depend>
</package>
