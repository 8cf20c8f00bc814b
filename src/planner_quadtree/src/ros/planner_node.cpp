// The planner and navigator as a stand-alone node (rosrun planner_quadtree planner_node).
#include "planner.h"
#include "shell_main.h"

int main(int argc, char** argv) {
  return planner_quadtree::ros_adapter::runNode<planner_quadtree::ros_adapter::Planner>(argc, argv,
                                                                                        "planner");
}
