#include "robot_driver/config/robot_description.h"

#include <fstream>
#include <set>
#include <sstream>

#include "robot_driver/config/yaml_reader.h"

namespace robot_driver {
namespace config {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A list that may be empty; `max` bounds it by what the boards' frames can index.
YamlReader sequence(const YamlReader& parent, const std::string& key, std::size_t min,
                    std::size_t max) {
  const YamlReader s = parent.child(key);
  if (!s.isSequence() || s.size() < min || s.size() > max) {
    parent.fail(key,
                "must list " + std::to_string(min) + " to " + std::to_string(max) + " entries");
  }
  return s;
}

void checkRange(const YamlReader& r, double min_range, double max_range) {
  if (!(min_range < max_range)) r.fail("min_range", "must be below max_range");
}

// Frame and joint names must be unique: tf and the URDF key on them.
class NameRegistry {
 public:
  void add(const YamlReader& where, const std::string& key, const std::string& name) {
    if (name.empty()) where.fail(key, "must not be empty");
    if (!names_.insert(name).second)
      where.fail(key, "repeats the frame or joint name '" + name + "'");
  }

 private:
  std::set<std::string> names_;
};

}  // namespace

double RobotDescription::countsPerMetre() const {
  return encoders.counts_per_revolution * encoders.gear_ratio / (2.0 * M_PI * wheels.radius);
}

std::vector<std::string> RobotDescription::sensorFrames() const {
  std::vector<std::string> frames{compassFrame()};
  for (std::size_t i = 0; i < sonar_belt.transducers.size(); ++i) frames.push_back(beltFrame(i));
  for (std::size_t t = 0; t < turrets.units.size(); ++t)
    for (std::size_t r = 0; r < turrets.units[t].receivers.size(); ++r)
      frames.push_back(receiverFrame(t, r));
  for (std::size_t b = 0; b < beacon_receivers.units.size(); ++b) frames.push_back(beaconFrame(b));
  for (std::size_t c = 0; c < cameras.size(); ++c) frames.push_back(cameraOpticalFrame(c));
  return frames;
}

std::vector<std::string> RobotDescription::beltTopics() const {
  std::vector<std::string> topics;
  for (std::size_t i = 0; i < sonar_belt.transducers.size(); ++i) topics.push_back(beltTopic(i));
  return topics;
}

std::vector<std::string> RobotDescription::turretTopics() const {
  std::vector<std::string> topics;
  for (std::size_t t = 0; t < turrets.units.size(); ++t)
    for (std::size_t r = 0; r < turrets.units[t].receivers.size(); ++r)
      topics.push_back(receiverTopic(t, r));
  return topics;
}

RobotDescription parseRobotDescription(const std::string& yaml_text) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string("robot description is not valid YAML: ") + e.what());
  }
  const YamlReader r(root, "");
  RobotDescription d;
  NameRegistry names;
  d.base_frame = r.get<std::string>("base_frame");
  names.add(r, "base_frame", d.base_frame);

  const YamlReader fp = r.child("footprint");
  d.footprint.length = fp.positive("length");
  d.footprint.width = fp.positive("width");
  d.footprint.height = fp.positive("height");
  d.footprint.mass = fp.positive("mass");

  const YamlReader w = r.child("wheels");
  d.wheels.radius = w.positive("radius");
  d.wheels.track = w.positive("track");
  d.wheels.max_speed = w.positive("max_speed");
  d.wheels.left_joint = w.get<std::string>("left_joint");
  d.wheels.right_joint = w.get<std::string>("right_joint");
  names.add(w, "left_joint", d.wheels.left_joint);
  names.add(w, "right_joint", d.wheels.right_joint);

  const YamlReader e = r.child("encoders");
  d.encoders.counts_per_revolution = e.get<int>("counts_per_revolution");
  if (d.encoders.counts_per_revolution <= 0) e.fail("counts_per_revolution", "must be positive");
  d.encoders.gear_ratio = e.positive("gear_ratio");
  d.encoders.counter_bits = e.get<int>("counter_bits");
  if (d.encoders.counter_bits != 16) e.fail("counter_bits", "must be 16 (HCTL-2020)");
  d.encoders.read_rate = e.positive("read_rate");
  d.encoders.left_direction = e.get<int>("left_direction");
  d.encoders.right_direction = e.get<int>("right_direction");
  for (const char* key : {"left_direction", "right_direction"}) {
    const int v = e.get<int>(key);
    if (v != 1 && v != -1) e.fail(key, "must be 1 or -1");
  }

  d.dynamos.rate = r.child("dynamos").positive("rate");

  const YamlReader c = r.child("compass");
  d.compass.frame = c.get<std::string>("frame");
  names.add(c, "frame", d.compass.frame);
  d.compass.x = c.finite("x");
  d.compass.y = c.finite("y");
  d.compass.z = c.finite("z");
  d.compass.yaw = c.finite("yaw_deg") * kDeg;
  d.compass.rate = c.positive("rate");
  d.compass.time_constant = c.get<double>("time_constant", 0.0);

  const YamlReader b = r.child("sonar_belt");
  d.sonar_belt.min_range = b.positive("min_range");
  d.sonar_belt.max_range = b.positive("max_range");
  checkRange(b, d.sonar_belt.min_range, d.sonar_belt.max_range);
  d.sonar_belt.field_of_view = b.positive("field_of_view");
  d.sonar_belt.rate = b.positive("rate");
  d.sonar_belt.z = b.finite("z");
  const YamlReader ts = sequence(b, "transducers", 0, 256);  // u8 index in BELT_ECHO
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const YamlReader t = ts.at(i);
    d.sonar_belt.transducers.push_back(
        {t.get<std::string>("name"), t.finite("x"), t.finite("y"), t.finite("yaw_deg") * kDeg});
    names.add(t, "name", "sonar_" + d.sonar_belt.transducers.back().name);
  }

  // Optional: a robot without turrets omits the section.
  if (r.has("turrets")) {
    const YamlReader tu = r.child("turrets");
    d.turrets.step_deg = tu.positive("step_deg");
    d.turrets.min_range = tu.positive("min_range");
    d.turrets.max_range = tu.positive("max_range");
    checkRange(tu, d.turrets.min_range, d.turrets.max_range);
    d.turrets.field_of_view = tu.positive("field_of_view");
    d.turrets.rate = tu.positive("rate");
    const YamlReader units = sequence(tu, "units", 0, 256);
    for (std::size_t i = 0; i < units.size(); ++i) {
      const YamlReader u = units.at(i);
      Turret t;
      t.name = u.get<std::string>("name");
      names.add(u, "name", t.name + "_link");
      names.add(u, "name", t.name + "_joint");
      t.x = u.finite("x");
      t.y = u.finite("y");
      t.z = u.finite("z");
      t.zero_yaw = u.finite("zero_yaw_deg") * kDeg;
      const YamlReader rx = sequence(u, "receivers", 1, kMaxTurretReceivers);
      for (std::size_t k = 0; k < rx.size(); ++k) {
        t.receivers.push_back({rx.at(k).get<std::string>("name"), rx.at(k).finite("offset")});
        names.add(rx.at(k), "name", t.name + "_" + t.receivers.back().name);
      }
      d.turrets.units.push_back(t);
    }
  }

  // Optional: a robot without beacon receivers omits the section.
  if (r.has("beacon_receivers")) {
    const YamlReader br = r.child("beacon_receivers");
    d.beacon_receivers.rate = br.positive("rate");
    d.beacon_receivers.range_stddev = br.positive("range_stddev");
    const YamlReader bu = sequence(br, "units", 0, 256);  // u8 index in BEACON_RANGE
    for (std::size_t i = 0; i < bu.size(); ++i) {
      const YamlReader u = bu.at(i);
      d.beacon_receivers.units.push_back(
          {u.get<std::string>("name"), u.finite("x"), u.finite("y"), u.finite("z")});
      names.add(u, "name", d.beacon_receivers.units.back().name);
    }
  }

  if (r.has("cameras")) {
    const YamlReader cu = sequence(r, "cameras", 0, 256);
    for (std::size_t i = 0; i < cu.size(); ++i) {
      const YamlReader u = cu.at(i);
      d.cameras.push_back({u.get<std::string>("name"), u.finite("x"), u.finite("y"), u.finite("z"),
                           u.finite("yaw_deg") * kDeg});
      names.add(u, "name", "camera_" + d.cameras.back().name + "_link");
    }
  }
  return d;
}

RobotDescription loadRobotDescription(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read robot description " + path);
  std::stringstream text;
  text << in.rdbuf();
  try {
    return parseRobotDescription(text.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace config
}  // namespace robot_driver
