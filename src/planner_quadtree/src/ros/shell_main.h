#pragma once
// A ROS shell class run as a stand-alone node (the nodelets run the same classes).
#include <ros/ros.h>

namespace planner_quadtree {
namespace ros_adapter {

template <class Shell>
int runNode(int argc, char** argv, const char* name) {
  ros::init(argc, argv, name);
  ros::NodeHandle nh, pnh("~");
  try {
    Shell shell(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("%s", e.what());
    return 1;
  }
  return 0;
}

}  // namespace ros_adapter
}  // namespace planner_quadtree
