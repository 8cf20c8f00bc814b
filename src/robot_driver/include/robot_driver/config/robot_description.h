#pragma once
// config/robot.yaml as C++ structures, read with yaml-cpp (no ROS), validated on load: a
// missing key, a wrong count of sensors or an impossible value is an error naming the key.

#include <string>
#include <vector>

namespace robot_driver {
namespace config {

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

struct Compass {
  std::string frame;
  double x = 0.0, y = 0.0, z = 0.0;
  double rate = 1.0, time_constant = 0.0;
};

struct Transducer {
  std::string name;
  double x = 0.0, y = 0.0, yaw = 0.0;  // yaw in rad (robot.yaml gives degrees)
};

struct SonarBelt {
  double min_range = 0.0, max_range = 0.0, field_of_view = 0.0, rate = 0.0, z = 0.0;
  std::vector<Transducer> transducers;  // ring order, index 0 forward
};

struct TurretReceiver {
  std::string name;
  double offset = 0.0;  // m along the turret's y axis
};

struct Turret {
  std::string name;
  double x = 0.0, y = 0.0, z = 0.0, zero_yaw = 0.0;  // rad
  std::vector<TurretReceiver> receivers;             // left, centre, right
};

struct Turrets {
  double step_deg = 3.0, min_range = 0.0, max_range = 0.0, field_of_view = 0.0, rate = 0.0;
  std::vector<Turret> units;  // front, rear
};

struct BeaconReceiver {
  std::string name;
  double x = 0.0, y = 0.0, z = 0.0;
};

struct BeaconReceivers {
  double rate = 0.0, range_stddev = 0.0;
  std::vector<BeaconReceiver> units;  // left, right
};

struct RobotDescription {
  std::string base_frame;
  Wheels wheels;
  Encoders encoders;
  Compass compass;
  SonarBelt sonar_belt;
  Turrets turrets;
  BeaconReceivers beacon_receivers;

  double countsPerMetre() const;
  // Frame names (docs/INTERFACES.md): sonar_belt_00, turret_front_link,
  // turret_front_rx_left, beacon_rx_left.
  std::string beltFrame(std::size_t i) const { return "sonar_" + sonar_belt.transducers[i].name; }
  std::string turretFrame(std::size_t t) const { return turrets.units[t].name + "_link"; }
  std::string receiverFrame(std::size_t t, std::size_t r) const {
    return turrets.units[t].name + "_" + turrets.units[t].receivers[r].name;
  }
};

// Throw std::runtime_error naming the file and the key at fault.
RobotDescription parseRobotDescription(const std::string& yaml_text);
RobotDescription loadRobotDescription(const std::string& path);

}  // namespace config
}  // namespace robot_driver
