// A state-fusion node as a stand-alone process, for a sensor on another host:
//   rosrun fusion_nodes state_fusion_node __name:=compass _sensor/type:=... (or a launch file)
#include <ros/ros.h>

#include <cstdio>

#include "state_fusion_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "state_fusion_node");
  ros::NodeHandle nh, pnh("~");
  try {
    fusion_nodes::StateFusionNode node(nh, pnh, ros::this_node::getName());
    ros::spin();  // one callback at a time, as in the nodelet
  } catch (const std::exception& e) {
    ROS_FATAL("%s", e.what());
    // rosconsole loses the last messages of a process that exits at once: a configuration
    // error must still be seen (as robot_sim's main).
    std::fprintf(stderr, "%s: %s\n", ros::this_node::getName().c_str(), e.what());
    return 1;
  }
  return 0;
}
