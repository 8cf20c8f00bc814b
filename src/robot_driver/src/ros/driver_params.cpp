#include "driver_params.h"

#include <XmlRpcValue.h>

#include <cmath>
#include <stdexcept>

#include "robot_driver/encoders/wheel_counter_tracker.h"

namespace robot_driver {
namespace ros_adapter {
namespace {

class Params {
 public:
  explicit Params(const ros::NodeHandle& nh) : nh_(nh) {}

  template <typename T>
  T get(const std::string& key, const T& fallback) const {
    T value;
    return nh_.getParam(key, value) ? value : fallback;
  }
  double positive(const std::string& key, double fallback) const {
    const double v = get(key, fallback);
    if (!(v > 0.0) || !std::isfinite(v)) fail(key, "must be a positive number");
    return v;
  }
  double nonNegative(const std::string& key, double fallback) const {
    const double v = get(key, fallback);
    if (!(v >= 0.0) || !std::isfinite(v)) fail(key, "must be zero or positive");
    return v;
  }
  std::string required(const std::string& key) const {
    std::string v;
    if (!nh_.getParam(key, v) || v.empty()) fail(key, "is required");
    return v;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw std::runtime_error("parameter " + nh_.resolveName(key) + " " + what);
  }
  const ros::NodeHandle& handle() const { return nh_; }

 private:
  ros::NodeHandle nh_;
};

transport::SerialSettings readPort(const Params& p, const std::string& ns, unsigned baud,
                                   double reconnect_period) {
  transport::SerialSettings s;
  s.device = p.required(ns + "/port");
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

double toDouble(XmlRpc::XmlRpcValue& v) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) return static_cast<int>(v);
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) return static_cast<double>(v);
  throw std::runtime_error("not a number");
}

compass::DeviationTable readDeviationTable(const Params& p, const std::string& key) {
  XmlRpc::XmlRpcValue table;
  if (!p.handle().getParam(key, table)) return {};
  if (table.getType() != XmlRpc::XmlRpcValue::TypeArray) {
    p.fail(key, "must be a list of [sensor_heading_deg, deviation_deg] pairs");
  }
  std::vector<std::pair<double, double>> points;
  for (int i = 0; i < table.size(); ++i) {
    XmlRpc::XmlRpcValue& row = table[i];
    try {
      if (row.getType() != XmlRpc::XmlRpcValue::TypeArray || row.size() != 2) {
        throw std::runtime_error("not a pair");
      }
      points.emplace_back(toDouble(row[0]), toDouble(row[1]));
    } catch (const std::exception&) {
      p.fail(key, "entry " + std::to_string(i) + " must be [sensor_heading_deg, deviation_deg]");
    }
  }
  try {
    return compass::DeviationTable(points);
  } catch (const std::invalid_argument& e) {
    p.fail(key, e.what());
  }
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

DriverParams readDriverParams(const ros::NodeHandle& pnh) {
  const Params p(pnh);
  DriverParams d;
  try {
    d.robot = config::loadRobotDescription(p.required("robot_file"));
    d.beacons = config::loadBeaconMap(p.required("beacons_file"));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("robot_driver: ") + e.what());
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

  boards::BoardLinkConfig link;
  link.use_board_time = p.get("use_board_time", true);
  link.clock_window = p.positive("clock_window", 30.0);
  link.latency = p.nonNegative("receive_latency", 0.0);

  // Motor / encoder board.
  const config::RobotDescription& r = d.robot;
  d.encoder_port = readPort(p, "encoders", 115200, reconnect);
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
    throw std::runtime_error("robot_driver: encoders.read_rate in " + p.required("robot_file") +
                             ": " + *error);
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
  d.compass_port = readPort(p, "compass", 4800, reconnect);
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
  c.conversion.deviation = readDeviationTable(p, "compass/deviation_table");
  d.roll_pitch_variance = p.positive("compass/roll_pitch_variance", 1e6);

  // Sonar board.
  d.sonar_port = readPort(p, "sonar", 115200, reconnect);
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
  d.beacon_port = readPort(p, "beacons", 115200, reconnect);
  d.beacons_board.receivers = r.beacon_receivers.units.size();
  d.beacons_board.emitters = d.beacons.emitters.size();
  d.beacons_board.max_range = p.positive("beacons/max_range", 30.0);
  d.beacons_board.link = link;
  return d;
}

}  // namespace ros_adapter
}  // namespace robot_driver
