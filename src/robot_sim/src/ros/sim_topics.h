#pragma once
// What the simulator publishes in both modes: ground truth (sim/ground_truth and the
// map -> truth/base_link transform), the true world and the a-priori map (latched), the
// moving obstacles and beacon emitters as markers, the camera images, and the fault state
// (sim/faults, latched). The cameras' frames are the URDF's (robot_urdf.py), published by
// robot_state_publisher. The generic robot's IMU (imu/data) and GNSS receiver (gps/fix), when
// sim.yaml enables them, with their mounts as static transforms from base_link (they are not
// in the thesis robot's URDF).

#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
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
  void onImu(const ImuReading& reading) override;
  void onGnss(const GnssReading& reading) override;

 private:
  void publishMaps();
  void publishObstacles(const TruthSample& sample);
  void publishMounts();

  const Simulator& simulator_;
  std::string base_frame_;
  ros::Publisher truth_, world_map_, prior_map_, obstacles_, faults_;
  struct CameraTopics {
    ros::Publisher image, info, depth;
    std::string frame;
  };
  std::map<std::string, CameraTopics> cameras_;
  ros::Publisher imu_, gnss_;
  std::string imu_frame_, gnss_frame_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  double last_markers_ = -1.0;
};

}  // namespace robot_sim
