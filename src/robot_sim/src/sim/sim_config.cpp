#include "robot_sim/sim/sim_config.h"

#include <algorithm>
#include <cmath>

#include "robot_driver/config/yaml_reader.h"

namespace robot_sim {

using robot_driver::config::YamlReader;

SimConfig defaultSimConfig(const RobotDescription& robot) {
  SimConfig c;
  c.compass.time_constant = robot.compass.time_constant;
  c.beacons.range_stddev = robot.beacon_receivers.range_stddev;
  c.belt.half_angle = robot.sonar_belt.field_of_view / 2;
  c.belt.min_range = robot.sonar_belt.min_range;
  c.belt.max_range = robot.sonar_belt.max_range;
  c.turret = c.belt;
  c.turret.half_angle = robot.turrets.field_of_view / 2;
  c.turret.min_range = robot.turrets.min_range;
  c.turret.max_range = robot.turrets.max_range;
  return c;
}

namespace {

void readSonar(const YamlReader& s, SonarParameters& p) {
  p.critical_angle =
      degToRad(s.number("critical_angle_deg", radToDeg(p.critical_angle), 0.0, 90.0));
  p.echo_snr_1m_db = s.number("echo_snr_1m_db", p.echo_snr_1m_db, -100.0, 200.0);
  p.spreading_db_per_decade =
      s.number("spreading_db_per_decade", p.spreading_db_per_decade, 0.0, 100.0);
  p.absorption_db_per_m = s.number("absorption_db_per_m", p.absorption_db_per_m, 0.0, 50.0);
  p.beam_edge_loss_db = s.number("beam_edge_loss_db", p.beam_edge_loss_db, 0.0, 200.0);
  p.diffuse_loss_db = s.number("diffuse_loss_db", p.diffuse_loss_db, 0.0, 100.0);
  p.amplitude_fluctuation_db =
      s.number("amplitude_fluctuation_db", p.amplitude_fluctuation_db, 0.0, 50.0);
  p.range_stddev = s.number("range_stddev", p.range_stddev, 0.0, 10.0);
  p.range_stddev_per_metre = s.number("range_stddev_per_metre", p.range_stddev_per_metre, 0.0, 1.0);
  p.miss_probability = s.number("miss_probability", p.miss_probability, 0.0, 1.0);
  p.spurious_probability = s.number("spurious_probability", p.spurious_probability, 0.0, 1.0);
}

// [x, y, z] of finite numbers.
Eigen::Vector3d readVector3(const YamlReader& r, const std::string& key,
                            const Eigen::Vector3d& fallback) {
  if (!r.has(key)) return fallback;
  const auto v = r.get<std::vector<double>>(key);
  if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
    r.fail(key, "must be [x, y, z] of three finite numbers");
  return {v[0], v[1], v[2]};
}

std::string readFrame(const YamlReader& r, const std::string& fallback) {
  const std::string frame = r.get<std::string>("frame", fallback);
  if (frame.empty() || frame.find_first_of(" /") != std::string::npos)
    r.fail("frame", "must be a frame name without spaces or slashes");
  return frame;
}

void readImu(const YamlReader& u, ImuParameters& p) {
  u.expectKeys({"enabled", "frame", "rate", "phase", "position", "roll_deg", "pitch_deg", "yaw_deg",
                "gyro_noise_density_deg", "gyro_bias_deg", "roll_pitch_stddev_deg",
                "yaw_stddev_deg", "yaw_drift_rate_deg"});
  p.enabled = u.get<bool>("enabled", p.enabled);
  p.frame = readFrame(u, p.frame);
  p.rate = u.number("rate", p.rate, 0.1, 1000.0);
  p.phase = u.number("phase", p.phase, 1e-6, 100.0);
  p.position = readVector3(u, "position", p.position);
  p.roll = degToRad(u.number("roll_deg", radToDeg(p.roll), -360.0, 360.0));
  p.pitch = degToRad(u.number("pitch_deg", radToDeg(p.pitch), -360.0, 360.0));
  p.yaw = degToRad(u.number("yaw_deg", radToDeg(p.yaw), -360.0, 360.0));
  p.gyro_noise_density =
      degToRad(u.number("gyro_noise_density_deg", radToDeg(p.gyro_noise_density), 0.0, 10.0));
  p.gyro_bias = readVector3(u, "gyro_bias_deg", p.gyro_bias * (180.0 / kPi)) * (kPi / 180.0);
  if (p.gyro_bias.cwiseAbs().maxCoeff() > degToRad(100.0))
    u.fail("gyro_bias_deg", "must be within +-100 deg/s per axis");
  p.roll_pitch_stddev =
      degToRad(u.number("roll_pitch_stddev_deg", radToDeg(p.roll_pitch_stddev), 0.0, 90.0));
  p.yaw_stddev = degToRad(u.number("yaw_stddev_deg", radToDeg(p.yaw_stddev), 0.0, 180.0));
  p.yaw_drift_rate =
      degToRad(u.number("yaw_drift_rate_deg", radToDeg(p.yaw_drift_rate), -10.0, 10.0));
}

void readGnss(const YamlReader& g, GnssParameters& p) {
  g.expectKeys({"enabled", "frame", "rate", "phase", "position", "datum", "horizontal_stddev",
                "vertical_stddev"});
  p.enabled = g.get<bool>("enabled", p.enabled);
  p.frame = readFrame(g, p.frame);
  p.rate = g.number("rate", p.rate, 0.01, 100.0);
  p.phase = g.number("phase", p.phase, 1e-6, 100.0);
  p.position = readVector3(g, "position", p.position);
  const YamlReader d = g.childOrEmpty("datum");
  d.expectKeys({"latitude", "longitude", "altitude"});
  p.datum.latitude = d.number("latitude", p.datum.latitude, -90.0, 90.0);
  p.datum.longitude = d.number("longitude", p.datum.longitude, -180.0, 180.0);
  p.datum.altitude = d.number("altitude", p.datum.altitude, -1000.0, 1e5);
  p.horizontal_stddev = g.number("horizontal_stddev", p.horizontal_stddev, 0.0, 1e4);
  p.vertical_stddev = g.number("vertical_stddev", p.vertical_stddev, 0.0, 1e4);
}

}  // namespace

robot_driver::compass::DeviationTable loadDeviationTable(const std::string& path) {
  return robot_driver::compass::readDeviationTable(YamlReader::loadFile(path), "deviation_table");
}

SimConfig loadSimConfig(const std::string& path, const RobotDescription& robot) {
  SimConfig c = defaultSimConfig(robot);
  const YamlReader doc = YamlReader::loadFile(path);
  doc.expectKeys({"seed", "physics_step", "truth_rate", "motion", "wheel_board", "compass",
                  "beacons", "sonar", "turrets", "cameras", "imu", "gnss", "route", "links",
                  "node"});
  c.seed = static_cast<uint64_t>(doc.number("seed", 1.0, 0.0, 9.0e15));
  c.physics_step = doc.number("physics_step", c.physics_step, 1e-4, 0.1);
  c.truth_rate = doc.number("truth_rate", c.truth_rate, 0.1, 1000.0);

  const YamlReader m = doc.childOrEmpty("motion");
  m.expectKeys({"motor_time_constant", "speed_noise_stddev", "speed_noise_correlation_time",
                "slip_mean", "slip_stddev", "slip_correlation_time", "radius_scale_left",
                "radius_scale_right", "track_scale", "blocked_wheel_spin", "command_timeout"});
  auto& mp = c.motion;
  mp.motor_time_constant = m.number("motor_time_constant", mp.motor_time_constant, 0.0, 10.0);
  mp.speed_noise_stddev = m.number("speed_noise_stddev", mp.speed_noise_stddev, 0.0, 1.0);
  mp.speed_noise_correlation_time =
      m.number("speed_noise_correlation_time", mp.speed_noise_correlation_time, 0.0, 100.0);
  mp.slip_mean = m.number("slip_mean", mp.slip_mean, -0.5, 0.9);
  mp.slip_stddev = m.number("slip_stddev", mp.slip_stddev, 0.0, 0.5);
  mp.slip_correlation_time =
      m.number("slip_correlation_time", mp.slip_correlation_time, 0.0, 100.0);
  mp.radius_scale_left = m.number("radius_scale_left", mp.radius_scale_left, 0.5, 1.5);
  mp.radius_scale_right = m.number("radius_scale_right", mp.radius_scale_right, 0.5, 1.5);
  mp.track_scale = m.number("track_scale", mp.track_scale, 0.5, 1.5);
  mp.blocked_wheel_spin = m.number("blocked_wheel_spin", mp.blocked_wheel_spin, 0.0, 1.0);
  c.command_timeout = m.number("command_timeout", c.command_timeout, 0.0, 1e6);

  const YamlReader w = doc.childOrEmpty("wheel_board");
  w.expectKeys({"phase", "dynamo_stddev", "dynamo_scale_error", "glitch_probability"});
  c.wheel_phase = w.number("phase", c.wheel_phase, 0.0, 100.0);
  c.wheel_board.dynamo_stddev = w.number("dynamo_stddev", c.wheel_board.dynamo_stddev, 0.0, 1.0);
  c.wheel_board.dynamo_scale_error =
      w.number("dynamo_scale_error", c.wheel_board.dynamo_scale_error, -0.5, 0.5);
  c.wheel_board.glitch_probability =
      w.number("glitch_probability", c.wheel_board.glitch_probability, 0.0, 1.0);

  const YamlReader k = doc.childOrEmpty("compass");
  k.expectKeys({"phase", "noise_stddev_deg", "resolution_deg", "calibration_file"});
  c.compass_phase = k.number("phase", c.compass_phase, 0.0, 100.0);
  c.compass.noise_stddev_deg = k.number("noise_stddev_deg", c.compass.noise_stddev_deg, 0.0, 90.0);
  c.compass.resolution_deg = k.number("resolution_deg", c.compass.resolution_deg, 0.0, 10.0);
  if (k.has("calibration_file")) {
    std::string file = k.get<std::string>("calibration_file");
    if (!file.empty() && file[0] != '/') {
      const auto slash = path.find_last_of('/');
      file = (slash == std::string::npos ? std::string(".") : path.substr(0, slash)) + "/" + file;
    }
    c.compass.deviation = loadDeviationTable(file);
  }

  const YamlReader b = doc.childOrEmpty("beacons");
  b.expectKeys({"phase", "max_range", "emitter_clearance"});
  c.beacon_phase = b.number("phase", c.beacon_phase, 0.0, 100.0);
  c.beacons.max_range = b.number("max_range", c.beacons.max_range, 0.1, 1e4);
  c.beacons.emitter_clearance =
      b.number("emitter_clearance", c.beacons.emitter_clearance, 0.0, 5.0);

  const YamlReader s = doc.childOrEmpty("sonar");
  s.expectKeys({"belt_phase", "pattern", "dead_zone", "critical_angle_deg", "echo_snr_1m_db",
                "spreading_db_per_decade", "absorption_db_per_m", "beam_edge_loss_db",
                "diffuse_loss_db", "amplitude_fluctuation_db", "range_stddev",
                "range_stddev_per_metre", "miss_probability", "spurious_probability",
                "surface_window_cells", "corner_eigen_ratio"});
  readSonar(s, c.belt);
  readSonar(s, c.turret);
  c.belt.min_range = s.number("dead_zone", c.belt.min_range, 0.0, c.belt.max_range);
  c.belt_phase = s.number("belt_phase", c.belt_phase, 0.0, 100.0);
  const std::string pattern = s.get<std::string>("pattern", "circular");
  using P = robot_driver::emulation::SonarPattern;
  if (pattern == "circular")
    c.pattern = P::kCircular;
  else if (pattern == "front_only")
    c.pattern = P::kFrontOnly;
  else if (pattern == "alternating")
    c.pattern = P::kAlternating;
  else
    throw s.error("pattern must be circular, front_only or alternating");
  c.surfaces.window_cells =
      static_cast<int>(s.number("surface_window_cells", c.surfaces.window_cells, 1, 10));
  c.surfaces.corner_eigen_ratio =
      s.number("corner_eigen_ratio", c.surfaces.corner_eigen_ratio, 0.0, 1.0);

  const YamlReader t = doc.childOrEmpty("turrets");
  t.expectKeys({"phases", "turn_rate_deg", "missed_step_probability"});
  if (t.has("phases")) c.turret_phases = t.get<std::vector<double>>("phases");
  c.turret_mechanism.turn_rate =
      degToRad(t.number("turn_rate_deg", radToDeg(c.turret_mechanism.turn_rate), 0.0, 1e5));
  c.turret_mechanism.missed_step_probability =
      t.number("missed_step_probability", c.turret_mechanism.missed_step_probability, 0.0, 1.0);

  readImu(doc.childOrEmpty("imu"), c.imu);
  readGnss(doc.childOrEmpty("gnss"), c.gnss);

  const YamlReader cams = doc.childOrEmpty("cameras");
  cams.expectKeys({"phase", "units"});
  c.camera_phase = cams.number("phase", c.camera_phase, 0.0, 100.0);
  // sim.yaml holds the image model of each camera by name; robot.yaml says which cameras the
  // robot has and where: every one needs a model, a model of a camera it lacks is unused.
  std::vector<CameraParameters> models;
  for (const auto& u : cams.sequence("units")) {
    u.expectKeys(
        {"name", "fov_deg", "width", "height", "rate", "max_range", "noise_stddev", "depth"});
    CameraParameters p;
    p.name = u.get<std::string>("name");
    p.field_of_view = degToRad(u.number("fov_deg", 45.0, 1.0, 170.0));
    p.width = static_cast<int>(u.number("width", p.width, 1, 4096));
    p.height = static_cast<int>(u.number("height", p.height, 1, 4096));
    p.rate = u.number("rate", p.rate, 1e-3, 100.0);
    p.max_range = u.number("max_range", p.max_range, 0.1, 1e4);
    p.noise_stddev = u.number("noise_stddev", p.noise_stddev, 0.0, 255.0);
    p.depth = u.get<bool>("depth", p.depth);
    models.push_back(p);
  }
  for (const auto& mount : robot.cameras) {
    const auto model = std::find_if(models.begin(), models.end(),
                                    [&](const auto& m) { return m.name == mount.name; });
    if (model == models.end())
      throw cams.error("no units entry for robot.yaml's camera '" + mount.name + "'");
    CameraParameters p = *model;
    p.mount = {mount.x, mount.y, mount.yaw};
    p.z = mount.z;
    c.cameras.push_back(p);
  }

  const YamlReader r = doc.childOrEmpty("route");
  r.expectKeys({"enabled", "control_period", "arrival_tolerance", "turn_in_place_deg",
                "heading_gain", "max_yaw_rate", "slow_down_distance", "min_speed"});
  auto& rp = c.route;
  c.route_enabled = r.get<bool>("enabled", c.route_enabled);
  rp.control_period = r.number("control_period", rp.control_period, 1e-3, 10.0);
  rp.arrival_tolerance = r.number("arrival_tolerance", rp.arrival_tolerance, 0.01, 10.0);
  rp.turn_in_place_angle =
      degToRad(r.number("turn_in_place_deg", radToDeg(rp.turn_in_place_angle), 1.0, 180.0));
  rp.heading_gain = r.number("heading_gain", rp.heading_gain, 0.0, 100.0);
  rp.max_yaw_rate = r.number("max_yaw_rate", rp.max_yaw_rate, 0.01, 100.0);
  rp.slow_down_distance = r.number("slow_down_distance", rp.slow_down_distance, 0.0, 100.0);
  rp.min_speed = r.number("min_speed", rp.min_speed, 0.0, 10.0);

  if (doc.has("links")) c.links = doc.get<std::vector<std::string>>("links");
  return c;
}

}  // namespace robot_sim
