// The driver as a stand-alone node (rosrun robot_driver robot_driver_node).
#include <ros/ros.h>

#include <cstdio>

#include "driver.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "robot_driver");
  ros::NodeHandle nh, pnh("~");
  try {
    robot_driver::ros_adapter::Driver driver(nh, pnh, ros::this_node::getName());
    // Two threads: a service waiting for the sonar board must not hold up cmd_vel.
    ros::AsyncSpinner spinner(2);
    spinner.start();
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("%s", e.what());
    // rosconsole loses the last messages of a process that exits at once: a configuration
    // error must still be seen (as robot_sim's main).
    std::fprintf(stderr, "%s: %s\n", ros::this_node::getName().c_str(), e.what());
    return 1;
  }
  return 0;
}
