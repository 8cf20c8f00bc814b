// The driver as a nodelet: load it into the shared manager (launch/driver.launch).
#include <nodelet/nodelet.h>

#include <memory>
#include <pluginlib/class_list_macros.hpp>

#include "driver.h"

namespace robot_driver {
namespace ros_adapter {

class DriverNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    // Multi-threaded handles: a service waiting for the sonar board must not hold up cmd_vel.
    try {
      driver_ = std::make_unique<Driver>(getMTNodeHandle(), getMTPrivateNodeHandle(), getName());
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }

  std::unique_ptr<Driver> driver_;
};

}  // namespace ros_adapter
}  // namespace robot_driver

PLUGINLIB_EXPORT_CLASS(robot_driver::ros_adapter::DriverNodelet, nodelet::Nodelet)
