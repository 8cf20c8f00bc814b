#include "driver_params.h"

#include <ros/console.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "robot_driver/compass/deviation_table.h"
#include "robot_driver/config/yaml_reader.h"
#include "robot_driver/encoders/wheel_counter_tracker.h"

namespace robot_driver {
namespace ros_adapter {
namespace {

// Typed access by slash-separated key ("encoders/speed_margin") that remembers every key
// it was asked for, so that what is left in the tree is unknown.
class Params {
 public:
  Params(const YAML::Node& tree, const std::string& ns) : root_(tree, "", ns, '/') {}

  template <typename T>
  T get(const std::string& key, const T& fallback) const {
    const auto [r, leaf] = locate(key);
    return r.template get<T>(leaf, fallback);
  }
  double positive(const std::string& key, double fallback) const {
    const auto [r, leaf] = locate(key);
    return r.positive(leaf, fallback);
  }
  double nonNegative(const std::string& key, double fallback) const {
    const auto [r, leaf] = locate(key);
    return r.nonNegative(leaf, fallback);
  }
  std::string required(const std::string& key) const {
    const std::string v = get<std::string>(key, "");
    if (v.empty()) fail(key, "is required");
    return v;
  }
  compass::DeviationTable deviationTable(const std::string& key) const {
    const auto [r, leaf] = locate(key);
    return compass::readDeviationTable(r, leaf);
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    const auto [r, leaf] = locate(key);
    r.fail(leaf, what);
  }
  std::string name(const std::string& key) const { return root_.name(key); }

  // Keys of the tree (leaves: scalars and lists) that nothing asked for.
  std::vector<std::string> unknownKeys() const {
    std::vector<std::string> unknown;
    collectUnknown(root_.node(), "", &unknown);
    return unknown;
  }

 private:
  // The map holding `key` and the key's last component. An intermediate key that is not a
  // map is an error: its children would otherwise all silently take their defaults.
  std::pair<config::YamlReader, std::string> locate(const std::string& key) const {
    used_.insert(key);
    config::YamlReader r = root_;
    std::string rest = key;
    for (auto slash = rest.find('/'); slash != std::string::npos; slash = rest.find('/')) {
      const std::string part = rest.substr(0, slash);
      if (r.has(part) && !r.node()[part].IsMap()) r.fail(part, "must be a map of parameters");
      r = r.childOrEmpty(part);
      rest = rest.substr(slash + 1);
    }
    return {r, rest};
  }
  void collectUnknown(const YAML::Node& node, const std::string& prefix,
                      std::vector<std::string>* unknown) const {
    for (const auto& kv : node) {
      const std::string key = prefix + kv.first.as<std::string>();
      if (used_.count(key)) continue;
      if (kv.second.IsMap()) {
        collectUnknown(kv.second, key + "/", unknown);
      } else {
        unknown->push_back(key);
      }
    }
  }

  config::YamlReader root_;
  mutable std::set<std::string> used_;
};

// The port of a board; required when the board is enabled.
transport::SerialSettings readPort(const Params& p, const std::string& ns, bool enabled,
                                   unsigned baud, double reconnect_period) {
  transport::SerialSettings s;
  s.device = enabled ? p.required(ns + "/port") : p.get<std::string>(ns + "/port", "");
  const int b = p.get(ns + "/baud", static_cast<int>(baud));
  if (b <= 0) p.fail(ns + "/baud", "must be positive");
  s.baud = static_cast<unsigned>(b);
  const std::string framing = p.get<std::string>(ns + "/framing", "8N1");
  if (!transport::parseFraming(framing, &s)) {
    p.fail(ns + "/framing", "must look like 8N1 (data bits 5-8, parity N/E/O, stop bits 1/2)");
  }
  s.hardware_flow_control = p.get(ns + "/hardware_flow_control", false);
  s.reconnect_period = reconnect_period;
  return s;
}

compass::CorrectionSource readSource(const Params& p, const std::string& key) {
  const std::string v = p.get<std::string>(key, "auto");
  if (v == "auto") return compass::CorrectionSource::kAuto;
  if (v == "configuration") return compass::CorrectionSource::kConfiguration;
  if (v == "sentence") return compass::CorrectionSource::kSentence;
  p.fail(key, "must be auto, configuration or sentence (got '" + v + "')");
}

std::set<nmea::HeadingKind> readSentences(const Params& p, const std::string& key) {
  const auto names = p.get<std::vector<std::string>>(key, {"HDG", "HDM", "HDT"});
  std::set<nmea::HeadingKind> kinds;
  for (const auto& n : names) {
    const auto kind = nmea::headingKindFromFormatter(n);
    if (!kind) p.fail(key, "lists '" + n + "'; the compass sentences are HDG, HDM and HDT");
    kinds.insert(*kind);
  }
  if (kinds.empty()) p.fail(key, "must list at least one sentence");
  return kinds;
}

}  // namespace

YAML::Node toYaml(XmlRpc::XmlRpcValue value) {
  switch (value.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return YAML::Node(static_cast<bool>(value));
    case XmlRpc::XmlRpcValue::TypeInt:
      return YAML::Node(static_cast<int>(value));
    case XmlRpc::XmlRpcValue::TypeDouble:
      return YAML::Node(static_cast<double>(value));
    case XmlRpc::XmlRpcValue::TypeString:
      return YAML::Node(static_cast<std::string>(value));
    case XmlRpc::XmlRpcValue::TypeArray: {
      YAML::Node list(YAML::NodeType::Sequence);
      for (int i = 0; i < value.size(); ++i) list.push_back(toYaml(value[i]));
      return list;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      YAML::Node map(YAML::NodeType::Map);
      for (auto& kv : value) map[kv.first] = toYaml(kv.second);
      return map;
    }
    default:  // invalid, date-time, binary: nothing the driver reads
      return YAML::Node(YAML::NodeType::Null);
  }
}

DriverParams readDriverParams(const YAML::Node& tree, const std::string& ns,
                              std::vector<std::string>* warnings) {
  const Params p(tree, ns);
  DriverParams d;
  BoardPresence& boards = d.boards;
  boards.encoders = p.get("encoders/enabled", true);
  boards.compass = p.get("compass/enabled", true);
  boards.sonar = p.get("sonar/enabled", true);
  boards.beacons = p.get("beacons/enabled", true);
  {
    const std::string robot_file = p.required("robot_file");
    d.robot = config::loadRobotDescription(robot_file);
    // The beacon map only matters to the beacon board.
    const std::string beacons_file = p.get<std::string>("beacons_file", "");
    if (boards.beacons || !beacons_file.empty()) {
      d.beacons = config::loadBeaconMap(p.required("beacons_file"));
    }
  }
  // tf_prefix style, as the URDF's (robot_urdf.py --prefix): every frame and joint name.
  d.robot.frame_prefix = p.get<std::string>("frame_prefix", "");
  d.odom_frame = p.get<std::string>("odom_frame", "odom");
  d.publish_odom_tf = p.get("publish_odom_tf", true);
  d.pose_unobserved_variance = p.positive("pose_unobserved_variance", 1e6);
  const double reconnect = p.positive("reconnect_period", 1.0);
  d.stale_periods = p.positive("stale_periods", 5.0);
  d.command_timeout = p.positive("command_timeout", 1.0);
  d.clock_sync_period = p.positive("clock_sync_period", 2.0);
  p.positive("diagnostic_period", 1.0);  // read by diagnostic_updater; checked here

  boards::BoardLinkConfig link;
  link.use_board_time = p.get("use_board_time", true);
  link.board_clock_is_host_time = p.get("board_clock_is_ros_time", false);
  link.clock.window = p.positive("clock_window", 30.0);
  link.clock.max_round_trip = p.positive("clock_max_round_trip", 0.05);
  link.host_clock = [] { return ros::Time::now().toSec(); };
  link.latency = p.nonNegative("receive_latency", 0.0);

  // Motor / encoder board.
  const config::RobotDescription& r = d.robot;
  d.encoder_port = readPort(p, "encoders", boards.encoders, 115200, reconnect);
  boards::EncoderBoardConfig& e = d.encoders;
  e.counts_per_revolution = r.encoders.counts_per_revolution * r.encoders.gear_ratio;
  e.wheel_radius = r.wheels.radius;
  e.track = r.wheels.track;
  e.max_speed = r.wheels.max_speed;
  e.limits.counts_per_metre = r.countsPerMetre();
  e.limits.max_speed = r.wheels.max_speed;
  e.limits.left_direction = r.encoders.left_direction;
  e.limits.right_direction = r.encoders.right_direction;
  e.limits.speed_margin = p.positive("encoders/speed_margin", 1.5);
  e.limits.slack_counts = p.nonNegative("encoders/slack_counts", 4.0);
  e.limits.dynamo_check = p.get("encoders/dynamo_check", true);
  e.limits.dynamo_tolerance = p.positive("encoders/dynamo_tolerance", 0.3);
  e.limits.resync_after = p.get("encoders/resync_after", 3);
  if (e.limits.resync_after < 1) p.fail("encoders/resync_after", "must be at least 1");
  if (const auto error = encoders::checkReadRate(e.limits, r.encoders.read_rate)) {
    throw std::runtime_error("encoders.read_rate in " + p.required("robot_file") + ": " + *error);
  }
  e.noise.variance_per_metre = p.nonNegative("encoders/variance_per_metre", 1e-4);
  const double metres_per_count = 1.0 / e.limits.counts_per_metre;
  // Two quantised readings per increment: each uniform over one count.
  e.noise.quantisation_variance = metres_per_count * metres_per_count / 6.0;
  e.dynamo_speed_stddev = p.positive("encoders/dynamo_speed_stddev", 0.01);
  e.link = link;
  d.command_rate = p.positive("encoders/command_rate", 10.0);
  d.cmd_vel_timeout = p.positive("encoders/cmd_vel_timeout", 0.5);

  // Compass (NMEA 0183).
  d.compass_port = readPort(p, "compass", boards.compass, 4800, reconnect);
  boards::CompassConfig& c = d.compass;
  const auto talkers = p.get<std::vector<std::string>>("compass/talkers", {"HC"});
  c.talkers = std::set<std::string>(talkers.begin(), talkers.end());
  c.sentences = readSentences(p, "compass/sentences");
  c.require_checksum = p.get("compass/require_checksum", true);
  c.latency = p.nonNegative("compass/latency", 0.0);
  c.conversion.variation_deg = p.get("compass/variation_deg", 0.0);
  if (!(std::fabs(c.conversion.variation_deg) <= 180.0)) {
    p.fail("compass/variation_deg", "must be within [-180, 180]");
  }
  c.conversion.deviation_source = readSource(p, "compass/deviation_source");
  c.conversion.variation_source = readSource(p, "compass/variation_source");
  c.conversion.hdm_is_deviation_corrected = p.get("compass/hdm_is_deviation_corrected", false);
  c.conversion.yaw_stddev = p.positive("compass/yaw_stddev", 0.0175);
  c.conversion.deviation = p.deviationTable("compass/deviation_table");
  d.roll_pitch_variance = p.positive("compass/roll_pitch_variance", 1e6);

  // Sonar board.
  d.sonar_port = readPort(p, "sonar", boards.sonar, 115200, reconnect);
  d.sonar.turret_step_deg = r.turrets.step_deg;
  d.sonar.belt_transducers = r.sonar_belt.transducers.size();
  for (const auto& t : r.turrets.units) d.sonar.turret_receivers.push_back(t.receivers.size());
  d.sonar.link = link;
  const std::string pattern = p.get<std::string>("sonar/pattern", "circular");
  if (pattern == "front_only") {
    d.initial_pattern = protocol::BeltPattern::kFrontOnly;
  } else if (pattern == "circular") {
    d.initial_pattern = protocol::BeltPattern::kCircular;
  } else if (pattern == "alternating") {
    d.initial_pattern = protocol::BeltPattern::kAlternating;
  } else {
    p.fail("sonar/pattern", "must be front_only, circular or alternating");
  }
  d.initial_max_range = p.positive("sonar/max_range", r.sonar_belt.max_range);
  if (d.initial_max_range < r.sonar_belt.min_range ||
      d.initial_max_range > r.sonar_belt.max_range) {
    p.fail("sonar/max_range", "must lie within the belt's range in robot.yaml");
  }

  // Beacon board.
  d.beacon_port = readPort(p, "beacons", boards.beacons, 115200, reconnect);
  d.beacons_board.receivers = r.beacon_receivers.units.size();
  d.beacons_board.emitters = d.beacons.emitters.size();
  d.beacons_board.max_range = p.positive("beacons/max_range", 30.0);
  d.beacons_board.link = link;

  if (warnings) {
    for (const auto& key : p.unknownKeys()) {
      warnings->push_back("unknown parameter " + p.name(key) + " (ignored; misspelt?)");
    }
  }
  return d;
}

DriverParams readDriverParams(const ros::NodeHandle& pnh) {
  XmlRpc::XmlRpcValue tree;
  if (!pnh.getParam(pnh.getNamespace(), tree)) {
    throw std::runtime_error("robot_driver: no parameters in " + pnh.getNamespace() +
                             " (load config/driver.yaml)");
  }
  std::vector<std::string> warnings;
  try {
    DriverParams d = readDriverParams(toYaml(tree), pnh.getNamespace(), &warnings);
    for (const auto& w : warnings) ROS_WARN("robot_driver: %s", w.c_str());
    return d;
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("robot_driver: ") + e.what());
  }
}

}  // namespace ros_adapter
}  // namespace robot_driver
