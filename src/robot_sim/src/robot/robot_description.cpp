#include "robot_sim/robot/robot_description.h"

#include "robot_sim/common/yaml_reader.h"

namespace robot_sim {
namespace {

MountedSensor mounted(const YamlReader& r, double default_z) {
  MountedSensor s;
  s.name = r.get<std::string>("name");
  s.pose = {r.number("x"), r.number("y"), degToRad(r.number("yaw_deg", 0.0, -360.0, 360.0))};
  s.z = r.number("z", default_z, -10.0, 10.0);
  return s;
}

}  // namespace

std::vector<Eigen::Vector2d> RobotDescription::footprint(const Pose2& pose) const {
  const double hl = length / 2, hw = width / 2;
  return {pose.transform({hl, hw}), pose.transform({-hl, hw}), pose.transform({-hl, -hw}),
          pose.transform({hl, -hw})};
}

RobotDescription loadRobotDescription(const std::string& path) {
  const YamlReader doc = YamlReader::loadFile(path);
  RobotDescription d;
  const YamlReader fp = doc.child("footprint");
  d.length = fp.number("length", 0.01, 10.0);
  d.width = fp.number("width", 0.01, 10.0);
  d.height = fp.number("height", d.height, 0.01, 10.0);

  const YamlReader wheels = doc.child("wheels");
  d.wheel_radius = wheels.number("radius", 0.001, 5.0);
  d.track = wheels.number("track", 0.01, 10.0);
  d.max_speed = wheels.number("max_speed", 0.01, 20.0);

  const YamlReader enc = doc.child("encoders");
  d.counts_per_revolution = static_cast<int>(enc.number("counts_per_revolution", 1, 1e7));
  d.gear_ratio = enc.number("gear_ratio", 1.0, 1e-3, 1e3);
  d.counter_bits = static_cast<int>(enc.number("counter_bits", 16, 8, 32));
  d.encoder_rate = enc.number("read_rate", 1e-3, 1e4);
  d.left_direction = enc.number("left_direction", 1, -1, 1) < 0 ? -1 : 1;
  d.right_direction = enc.number("right_direction", 1, -1, 1) < 0 ? -1 : 1;
  d.dynamo_rate = doc.childOrEmpty("dynamos").number("rate", d.encoder_rate, 1e-3, 1e4);

  const YamlReader compass = doc.child("compass");
  d.compass.name = compass.get<std::string>("frame", "compass_link");
  d.compass.pose = {compass.number("x", 0.0, -10, 10), compass.number("y", 0.0, -10, 10), 0.0};
  d.compass.z = compass.number("z", 0.0, -10, 10);
  d.compass_rate = compass.number("rate", 1e-3, 1e3);
  d.compass_time_constant = compass.number("time_constant", 0.0, 1e4);

  const YamlReader belt = doc.child("sonar_belt");
  d.belt_min_range = belt.number("min_range", 0.0, 100.0);
  d.belt_max_range = belt.number("max_range", d.belt_min_range, 100.0);
  d.belt_field_of_view = belt.number("field_of_view", 1e-3, 3.2);
  d.belt_rate = belt.number("rate", 1e-3, 1e3);
  const double belt_z = belt.number("z", 0.0, -10, 10);
  for (const auto& t : belt.sequence("transducers")) d.belt.push_back(mounted(t, belt_z));
  if (d.belt.empty() || d.belt.size() > 255) throw belt.error("needs 1 to 255 transducers");

  const YamlReader turrets = doc.child("turrets");
  d.turret_step = degToRad(turrets.number("step_deg", 0.01, 90.0));
  d.turret_min_range = turrets.number("min_range", 0.0, 100.0);
  d.turret_max_range = turrets.number("max_range", d.turret_min_range, 100.0);
  d.turret_field_of_view = turrets.number("field_of_view", 1e-3, 3.2);
  d.turret_rate = turrets.number("rate", 1e-3, 1e3);
  for (const auto& u : turrets.sequence("units")) {
    TurretDescription t;
    t.name = u.get<std::string>("name");
    t.pose = {u.number("x"), u.number("y"), degToRad(u.number("zero_yaw_deg", 0.0, -360, 360))};
    t.z = u.number("z", 0.0, -10, 10);
    for (const auto& rx : u.sequence("receivers")) {
      t.receiver_names.push_back(rx.get<std::string>("name"));
      t.receiver_offsets.push_back(rx.number("offset", -1.0, 1.0));
    }
    if (t.receiver_names.size() != 3) throw u.error("a triaural turret needs 3 receivers");
    d.turrets.push_back(t);
  }
  if (d.turrets.size() > 255) throw turrets.error("too many turrets");

  const YamlReader beacons = doc.child("beacon_receivers");
  d.beacon_rate = beacons.number("rate", 1e-3, 1e3);
  d.beacon_range_stddev = beacons.number("range_stddev", 0.0, 10.0);
  for (const auto& u : beacons.sequence("units")) d.beacon_receivers.push_back(mounted(u, 0.0));
  if (d.beacon_receivers.size() > 255) throw beacons.error("too many receivers");
  return d;
}

}  // namespace robot_sim
