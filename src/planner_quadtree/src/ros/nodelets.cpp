// The planner and motor control as nodelets (launch/planner.launch loads both into the
// fusion manager); planner_node.cpp and motor_control_node.cpp run the same classes alone.
#include <nodelet/nodelet.h>

#include <memory>
#include <pluginlib/class_list_macros.hpp>

#include "motor_control.h"
#include "planner.h"

namespace planner_quadtree {
namespace ros_adapter {

template <class Shell>
class ShellNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      shell_ = std::make_unique<Shell>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }
  std::unique_ptr<Shell> shell_;
};

class PlannerNodelet : public ShellNodelet<Planner> {};
class MotorControlNodelet : public ShellNodelet<MotorControlNode> {};

}  // namespace ros_adapter
}  // namespace planner_quadtree

PLUGINLIB_EXPORT_CLASS(planner_quadtree::ros_adapter::PlannerNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(planner_quadtree::ros_adapter::MotorControlNodelet, nodelet::Nodelet)
