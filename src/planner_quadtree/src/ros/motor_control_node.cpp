// Motor control as a stand-alone node (rosrun planner_quadtree motor_control_node).
#include "motor_control.h"
#include "shell_main.h"

int main(int argc, char** argv) {
  return planner_quadtree::ros_adapter::runNode<planner_quadtree::ros_adapter::MotorControlNode>(
      argc, argv, "motor_control");
}
