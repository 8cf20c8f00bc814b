#pragma once
// config/robot.yaml as C++ structures, read with yaml-cpp (no ROS), validated on load: a
// missing key, a duplicate name or an impossible value is an error naming the key. The one
// description of the robot's layout: the driver, the simulator (robot_sim) and the URDF
// generator (scripts/robot_urdf.py) read it. Any number of belt transducers, turrets (each
// with 1-8 receivers) and beacon receivers, zero included: a robot without turrets or
// beacons omits the section.

#include <cstddef>
#include <string>
#include <vector>

namespace robot_driver {
namespace config {

struct Footprint {
  double length = 0.0, width = 0.0, height = 0.0;  // m, along x, y, z
  double mass = 0.0;                               // kg
};

struct Wheels {
  double radius = 0.0, track = 0.0, max_speed = 0.0;
  std::string left_joint, right_joint;
};

struct Encoders {
  int counts_per_revolution = 0;
  double gear_ratio = 1.0;
  int counter_bits = 16;
  double read_rate = 0.0;
  int left_direction = 1, right_direction = 1;
};

struct Dynamos {
  double rate = 0.0;  // Hz
};

struct Compass {
  std::string frame;
  double x = 0.0, y = 0.0, z = 0.0;
  double yaw = 0.0;  // rad, mounting yaw of the compass's forward axis in base_link
  double rate = 1.0, time_constant = 0.0;
};

struct Transducer {
  std::string name;
  double x = 0.0, y = 0.0, yaw = 0.0;  // yaw in rad (robot.yaml gives degrees)
};

struct SonarBelt {
  double min_range = 0.0, max_range = 0.0, field_of_view = 0.0, rate = 0.0, z = 0.0;
  std::vector<Transducer> transducers;  // ring order; the board's transducer index
};

struct TurretReceiver {
  std::string name;
  double offset = 0.0;  // m along the turret's y axis
};

struct Turret {
  std::string name;
  double x = 0.0, y = 0.0, z = 0.0, zero_yaw = 0.0;  // rad
  std::vector<TurretReceiver> receivers;             // the board's receiver order
};

// The protocol's TURRET_ECHO flags have one bit per receiver.
constexpr std::size_t kMaxTurretReceivers = 8;

struct Turrets {
  double step_deg = 3.0, min_range = 0.0, max_range = 0.0, field_of_view = 0.0, rate = 0.0;
  std::vector<Turret> units;  // the board's turret index
};

struct BeaconReceiver {
  std::string name;
  double x = 0.0, y = 0.0, z = 0.0;
};

struct BeaconReceivers {
  double rate = 0.0, range_stddev = 0.0;
  std::vector<BeaconReceiver> units;  // the board's receiver index
};

struct Camera {
  std::string name;
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;  // rad
};

struct RobotDescription {
  std::string base_frame;
  Footprint footprint;
  Wheels wheels;
  Encoders encoders;
  Dynamos dynamos;
  Compass compass;
  SonarBelt sonar_belt;
  Turrets turrets;
  BeaconReceivers beacon_receivers;
  std::vector<Camera> cameras;

  // Prepended to every frame and joint name below (tf_prefix style, e.g. "robot1/"); not in
  // robot.yaml: the driver's ~frame_prefix parameter sets it, as robot_urdf.py --prefix
  // does for the URDF.
  std::string frame_prefix;

  double countsPerMetre() const;
  // Frame and joint names (docs/INTERFACES.md), the URDF's link names: base_link,
  // compass_link, sonar_belt_00, turret_front_link, turret_front_joint,
  // turret_front_rx_left, beacon_rx_left, left_wheel_joint, camera_left_link.
  std::string baseFrame() const { return frame_prefix + base_frame; }
  std::string compassFrame() const { return frame_prefix + compass.frame; }
  std::string beltFrame(std::size_t i) const {
    return frame_prefix + "sonar_" + sonar_belt.transducers.at(i).name;
  }
  std::string turretFrame(std::size_t t) const {
    return frame_prefix + turrets.units.at(t).name + "_link";
  }
  std::string turretJoint(std::size_t t) const {
    return frame_prefix + turrets.units.at(t).name + "_joint";
  }
  std::string receiverFrame(std::size_t t, std::size_t r) const {
    return frame_prefix + turrets.units.at(t).name + "_" + turrets.units.at(t).receivers.at(r).name;
  }
  std::string beaconFrame(std::size_t b) const {
    return frame_prefix + beacon_receivers.units.at(b).name;
  }
  std::string leftWheelJoint() const { return frame_prefix + wheels.left_joint; }
  std::string rightWheelJoint() const { return frame_prefix + wheels.right_joint; }
  std::string cameraFrame(std::size_t c) const {
    return frame_prefix + "camera_" + cameras.at(c).name + "_link";
  }
  std::string cameraOpticalFrame(std::size_t c) const {
    return frame_prefix + "camera_" + cameras.at(c).name + "_optical_frame";
  }
  // Every sensor frame the description defines (not the base, the turret links or joints).
  std::vector<std::string> sensorFrames() const;

  // The driver's sensor_msgs/Range topics (relative names): sonar/belt_00,
  // sonar/turret_front/rx_left.
  std::string beltTopic(std::size_t i) const {
    return "sonar/" + sonar_belt.transducers.at(i).name;
  }
  std::string receiverTopic(std::size_t t, std::size_t r) const {
    return "sonar/" + turrets.units.at(t).name + "/" + turrets.units.at(t).receivers.at(r).name;
  }
  std::vector<std::string> beltTopics() const;
  std::vector<std::string> turretTopics() const;  // every receiver of every turret
};

// Throw std::runtime_error naming the file and the key at fault.
RobotDescription parseRobotDescription(const std::string& yaml_text);
RobotDescription loadRobotDescription(const std::string& path);

}  // namespace config
}  // namespace robot_driver
