<?xml version="1.0"?>
<package format="2">
  <name>planner_quadtree</name>
  <version>0.1.0</version>
  <description>
    Path planning of the thesis (chapter 5.3.3): a quadtree local map built from the
    occupancy map, a visibility roadmap over the free cells' corners, Dijkstra, local
    replanning around new obstacles, and the navigator that tracks the path.
  </description>
  <maintainer email="maintainers@multisensor-fusion.org">Multisensor Fusion Maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
</package>
