#include "robot_sim/robot/robot_description.h"

#include "robot_driver/config/robot_description.h"
#include "robot_driver/config/yaml_reader.h"

namespace robot_sim {

using robot_driver::config::YamlReader;

std::vector<Eigen::Vector2d> RobotDescription::footprint(const Pose2& pose) const {
  const double hl = length / 2, hw = width / 2;
  return {pose.transform({hl, hw}), pose.transform({-hl, hw}), pose.transform({-hl, -hw}),
          pose.transform({hl, -hw})};
}

RobotDescription loadRobotDescription(const std::string& path) {
  // The driver's parser validates the file; the simulator adds the keys only it needs.
  const robot_driver::config::RobotDescription r = robot_driver::config::loadRobotDescription(path);
  RobotDescription d;
  d.wheel_radius = r.wheels.radius;
  d.track = r.wheels.track;
  d.max_speed = r.wheels.max_speed;
  d.counts_per_revolution = r.encoders.counts_per_revolution;
  d.gear_ratio = r.encoders.gear_ratio;
  d.counter_bits = r.encoders.counter_bits;
  d.encoder_rate = r.encoders.read_rate;
  d.left_direction = r.encoders.left_direction;
  d.right_direction = r.encoders.right_direction;

  d.compass = {r.compass.frame, {r.compass.x, r.compass.y, 0.0}, r.compass.z};
  d.compass_rate = r.compass.rate;
  d.compass_time_constant = r.compass.time_constant;

  d.belt_min_range = r.sonar_belt.min_range;
  d.belt_max_range = r.sonar_belt.max_range;
  d.belt_field_of_view = r.sonar_belt.field_of_view;
  d.belt_rate = r.sonar_belt.rate;
  for (const auto& t : r.sonar_belt.transducers)
    d.belt.push_back({t.name, {t.x, t.y, t.yaw}, r.sonar_belt.z});

  d.turret_step = degToRad(r.turrets.step_deg);
  d.turret_min_range = r.turrets.min_range;
  d.turret_max_range = r.turrets.max_range;
  d.turret_field_of_view = r.turrets.field_of_view;
  d.turret_rate = r.turrets.rate;
  for (const auto& u : r.turrets.units) {
    TurretDescription t;
    t.name = u.name;
    t.pose = {u.x, u.y, u.zero_yaw};
    t.z = u.z;
    for (const auto& rx : u.receivers) {
      t.receiver_names.push_back(rx.name);
      t.receiver_offsets.push_back(rx.offset);
    }
    d.turrets.push_back(t);
  }

  d.beacon_rate = r.beacon_receivers.rate;
  d.beacon_range_stddev = r.beacon_receivers.range_stddev;
  for (const auto& u : r.beacon_receivers.units)
    d.beacon_receivers.push_back({u.name, {u.x, u.y, 0.0}, u.z});

  const YamlReader doc = YamlReader::loadFile(path);
  const YamlReader fp = doc.child("footprint");
  d.length = fp.number("length", 0.01, 10.0);
  d.width = fp.number("width", 0.01, 10.0);
  d.height = fp.number("height", d.height, 0.01, 10.0);
  d.dynamo_rate = doc.childOrEmpty("dynamos").number("rate", d.encoder_rate, 1e-3, 1e4);
  return d;
}

}  // namespace robot_sim
