#pragma once
// What the simulator publishes in both modes: ground truth (sim/ground_truth and the
// map -> truth/base_link transform), the true world and the a-priori map (latched), the
// moving obstacles and beacon emitters as markers, the camera images, and the fault state
// (sim/faults, latched). The cameras' frames are the URDF's (robot_urdf.py), published by
// robot_state_publisher.

#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <map>
#include <string>

#include "robot_sim/sim/simulator.h"

namespace robot_sim {

class SimTopics : public SimObserver {
 public:
  SimTopics(ros::NodeHandle& nh, const Simulator& simulator);

  void onTruth(const TruthSample& sample) override;
  void onCamera(const CameraFrame& frame) override;
  void onFaults(const FaultState& state) override;

 private:
  void publishMaps();
  void publishObstacles(const TruthSample& sample);

  const Simulator& simulator_;
  std::string base_frame_;
  ros::Publisher truth_, world_map_, prior_map_, obstacles_, faults_;
  struct CameraTopics {
    ros::Publisher image, info, depth;
    std::string frame;
  };
  std::map<std::string, CameraTopics> cameras_;
  tf2_ros::TransformBroadcaster tf_;
  double last_markers_ = -1.0;
};

}  // namespace robot_sim
