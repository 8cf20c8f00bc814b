// The robot_sim node: loads robot.yaml, sim.yaml, a world and a fault schedule, and runs the
// simulator in simulated time, publishing /clock at the chosen real-time factor. Output goes
// to the driver's board emulators on ptys (output: pty) or straight to the driver's topics
// (output: direct). Parameters: docs/simulator.md and config/sim.yaml.

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_srvs/Empty.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <type_traits>

#include "direct_topics.h"
#include "robot_driver/config/yaml_reader.h"
#include "robot_driver/emulation/board_emulators.h"
#include "robot_sim/sim/real_time_pacer.h"
#include "robot_sim/sim/simulator.h"
#include "sim_topics.h"

namespace robot_sim {

using robot_driver::config::YamlReader;
namespace {

namespace emu = robot_driver::emulation;

struct NodeOptions {
  std::string output = "direct";
  double real_time_factor = 1.0;
  double clock_step = 0.01;
  double duration = 0.0;
  std::string device_dir = "/tmp/robot_sim";
  double compass_handoff = 0.05;  // s of wall time, see sim.yaml
};

// Hands every reading to two sinks: the board emulators and the measurement record.
class TeeSink : public emu::ReadingSink {
 public:
  TeeSink(emu::ReadingSink& a, emu::ReadingSink& b) : a_(a), b_(b) {}
  void onWheels(const emu::WheelReading& r) override { a_.onWheels(r), b_.onWheels(r); }
  void onCompass(const emu::CompassReading& r) override { a_.onCompass(r), b_.onCompass(r); }
  void onSonar(const emu::SonarReading& r) override { a_.onSonar(r), b_.onSonar(r); }
  void onTurret(const emu::TurretReading& r) override { a_.onTurret(r), b_.onTurret(r); }
  void onBeacon(const emu::BeaconReading& r) override { a_.onBeacon(r), b_.onBeacon(r); }

 private:
  emu::ReadingSink& a_;
  emu::ReadingSink& b_;
};

// Waits (at most until `deadline`) until the driver has read what is queued for `board`.
// The pty hands written bytes to its reader asynchronously: bytes that never showed as unread
// within 5 ms were taken at once.
bool waitUntilRead(emu::BoardEmulators& emulators, emu::Board board,
                   std::chrono::steady_clock::time_point deadline) {
  using Clock = std::chrono::steady_clock;
  const auto written = Clock::now();
  bool seen = false;
  while (Clock::now() < deadline) {
    emulators.poll();
    if (emulators.unreadBytes(board) > 0) {
      seen = true;
    } else if (seen || Clock::now() - written > std::chrono::milliseconds(5)) {
      return true;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  return false;
}

// The compass has no board clock: the driver stamps a sentence with its ROS time when the '$'
// arrives, and on a busy machine its view of /clock may lag by many steps. So the encoder
// board first announces the time (an IDENT answer; the driver's board clocks run on ROS time
// and it takes the later of the two), then the sentence is written, and the clock holds
// until the driver has read it (at most `timeout` of wall time). False on a timeout.
// announce: someone reads the encoder board (a driver without it would not see the time).
bool handOffCompass(emu::BoardEmulators& emulators, double timeout, bool announce) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(timeout));
  bool announced = true;
  if (announce) {
    emulators.hold(emu::Board::kCompass, true);
    emulators.announceTime(emu::Board::kEncoders);
    announced = waitUntilRead(emulators, emu::Board::kEncoders, deadline);
    emulators.hold(emu::Board::kCompass, false);
  }
  return waitUntilRead(emulators, emu::Board::kCompass, deadline) && announced;
}

// Optional parameters: absent keeps `value`; a value of another type is an error naming it.
// A number may be written as an integer.
template <typename T>
void strictParam(const ros::NodeHandle& pnh, const std::string& name, T& value) {
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam(name, v)) return;
  using X = XmlRpc::XmlRpcValue;
  if constexpr (std::is_same_v<T, bool>) {
    if (v.getType() == X::TypeBoolean) return void(value = static_cast<bool>(v));
    throw std::runtime_error("parameter ~" + name + " must be true or false");
  } else if constexpr (std::is_same_v<T, int>) {
    if (v.getType() == X::TypeInt) return void(value = static_cast<int>(v));
    throw std::runtime_error("parameter ~" + name + " must be an integer");
  } else if constexpr (std::is_same_v<T, double>) {
    if (v.getType() == X::TypeInt) return void(value = static_cast<int>(v));
    if (v.getType() == X::TypeDouble) return void(value = static_cast<double>(v));
    throw std::runtime_error("parameter ~" + name + " must be a number");
  } else {
    static_assert(std::is_same_v<T, std::string>, "bool, int, double or std::string");
    if (v.getType() == X::TypeString) return void(value = static_cast<std::string>(v));
    throw std::runtime_error("parameter ~" + name + " must be a string");
  }
}

// sim.yaml's node section, then the node's private parameters on top.
NodeOptions nodeOptions(const std::string& config_file, const ros::NodeHandle& pnh) {
  NodeOptions o;
  if (!config_file.empty()) {
    const YamlReader node = YamlReader::loadFile(config_file).childOrEmpty("node");
    node.expectKeys(
        {"output", "real_time_factor", "clock_step", "duration", "device_dir", "compass_handoff"});
    o.output = node.get<std::string>("output", o.output);
    o.real_time_factor = node.number("real_time_factor", o.real_time_factor, 0.0, 1e6);
    o.clock_step = node.number("clock_step", o.clock_step, 1e-4, 1.0);
    o.duration = node.number("duration", o.duration, 0.0, 1e9);
    o.device_dir = node.get<std::string>("device_dir", o.device_dir);
    o.compass_handoff = node.number("compass_handoff", o.compass_handoff, 0.0, 1.0);
  }
  strictParam(pnh, "output", o.output);
  strictParam(pnh, "real_time_factor", o.real_time_factor);
  strictParam(pnh, "clock_step", o.clock_step);
  strictParam(pnh, "duration", o.duration);
  strictParam(pnh, "device_dir", o.device_dir);
  strictParam(pnh, "compass_handoff", o.compass_handoff);
  if (o.output != "direct" && o.output != "pty")
    throw std::runtime_error("~output must be direct or pty, not '" + o.output + "'");
  if (!(o.real_time_factor >= 0.0) || !(o.clock_step > 0.0) || !(o.duration >= 0.0) ||
      !(o.compass_handoff >= 0.0 && o.compass_handoff <= 1.0))
    throw std::runtime_error(
        "~real_time_factor, ~clock_step and ~duration must be >= 0 (step > 0), "
        "~compass_handoff within [0, 1] s");
  return o;
}

std::string required(const ros::NodeHandle& pnh, const std::string& name) {
  std::string value;
  if (!pnh.getParam(name, value) || value.empty())
    throw std::runtime_error("parameter ~" + name + " is required");
  return value;
}

int run() {
  ros::NodeHandle nh, pnh("~");
  const std::string robot_file = required(pnh, "robot_description_file");
  const std::string world_dir = required(pnh, "world");
  std::string config_file, faults_file;
  strictParam(pnh, "config", config_file);
  strictParam(pnh, "faults", faults_file);

  RobotDescription robot = loadRobotDescription(robot_file);
  // As the driver's ~frame_prefix and robot_urdf.py --prefix: every frame and joint name.
  strictParam(pnh, "frame_prefix", robot.frame_prefix);
  SimConfig config =
      config_file.empty() ? defaultSimConfig(robot) : loadSimConfig(config_file, robot);
  int seed = -1;  // negative: sim.yaml's seed
  strictParam(pnh, "seed", seed);
  if (seed >= 0) config.seed = static_cast<uint64_t>(seed);
  strictParam(pnh, "route", config.route_enabled);
  bool cameras = true;
  strictParam(pnh, "cameras", cameras);
  if (!cameras) config.cameras.clear();
  // The generic robot's sensors, on top of sim.yaml's imu.enabled and gnss.enabled.
  strictParam(pnh, "imu", config.imu.enabled);
  strictParam(pnh, "gnss", config.gnss.enabled);
  const NodeOptions options = nodeOptions(config_file, pnh);
  WorldDescription world = loadWorld(world_dir);
  FaultSchedule faults = faults_file.empty() ? FaultSchedule() : FaultSchedule::load(faults_file);

  Simulator sim(robot, config, world, faults);
  const double variation = world.magnetic.variationDeg();

  std::unique_ptr<emu::BoardEmulators> emulators;
  std::unique_ptr<DirectTopics> direct, measured;
  std::unique_ptr<TeeSink> tee;
  DirectTopicsOptions d;
  d.deviation = config.compass.deviation;  // a perfectly calibrated "driver"
  d.variation_deg = variation;
  d.yaw_stddev = degToRad(config.compass.noise_stddev_deg);
  if (options.output == "pty") {
    emu::EmulatorOptions eo;
    ::mkdir(options.device_dir.c_str(), 0755);
    for (emu::Board b : emu::kAllBoards) {
      eo.links[b] = options.device_dir + "/" + emu::boardName(b);
      pnh.setParam(std::string("devices/") + emu::boardName(b), eo.links[b]);
    }
    eo.compass_variation_deg = variation;
    eo.turret_step_deg = robot.turrets.step_deg;
    eo.turrets = robot.turrets.units.size();
    eo.clock = [&sim] { return sim.time(); };  // board time for IDENT answers
    emulators = std::make_unique<emu::BoardEmulators>(&sim, eo);
    // The ground truth of every reading, in the driver's topics stamped with the instant it
    // was taken: sim/measured/<topic> (docs/simulator.md).
    DirectTopicsOptions record = d;
    record.record_only = true;
    ros::NodeHandle record_nh(nh, "sim/measured");
    measured = std::make_unique<DirectTopics>(record_nh, robot, sim, record);
    tee = std::make_unique<TeeSink>(*emulators, *measured);
    sim.setReadingSink(tee.get());
    for (emu::Board b : emu::kAllBoards)
      ROS_INFO("robot_sim: %s board on %s (%s)", emu::boardName(b), eo.links[b].c_str(),
               emulators->devicePath(b).c_str());
  } else {
    direct = std::make_unique<DirectTopics>(nh, robot, sim, d);
    sim.setReadingSink(direct.get());
  }
  SimTopics topics(nh, sim);
  sim.setObserver(&topics);
  ros::Publisher clock = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  // Paused, the clock stands still: a test subscribes (and waits for the driver) first.
  bool paused = false;
  strictParam(pnh, "paused", paused);
  ros::ServiceServer pause =
      nh.advertiseService<std_srvs::Empty::Request, std_srvs::Empty::Response>("sim/pause",
                                                                               [&](auto&, auto&) {
                                                                                 paused = true;
                                                                                 return true;
                                                                               });
  ros::ServiceServer unpause =
      nh.advertiseService<std_srvs::Empty::Request, std_srvs::Empty::Response>("sim/unpause",
                                                                               [&](auto&, auto&) {
                                                                                 paused = false;
                                                                                 return true;
                                                                               });

  RealTimePacer pacer(options.real_time_factor);
  diagnostic_updater::Updater updater(nh);
  updater.setHardwareID("robot_sim");
  updater.add("simulator", [&](diagnostic_updater::DiagnosticStatusWrapper& s) {
    const auto active = sim.faults().activeAt(sim.time());
    s.summary(active.empty() ? diagnostic_msgs::DiagnosticStatus::OK
                             : diagnostic_msgs::DiagnosticStatus::WARN,
              active.empty() ? "running" : "running with injected faults");
    s.add("world", world.name);
    s.add("output", options.output);
    s.add("simulated time", sim.time());
    s.add("real-time factor target", options.real_time_factor);
    s.add("real-time factor achieved", pacer.achievedFactor(sim.time()));
    s.add("times it fell behind", pacer.lags());
    s.add("collisions", sim.drive().collisions());
    s.add("rejected commands", sim.rejectedCommands());
    s.add("ignored commands (route driving)", sim.ignoredCommands());
    s.add("active faults", active.size());
    for (const auto& kv : sim.readingCounts()) s.add("readings " + kv.first, kv.second);
    if (direct) direct->diagnose(s);
    if (emulators)
      for (emu::Board b : emu::kAllBoards) {
        const emu::BoardStats st = emulators->stats(b);
        s.add(std::string(emu::boardName(b)) + " bytes dropped", st.bytes_dropped);
        s.add(std::string(emu::boardName(b)) + " rejected commands", st.rejected_commands);
      }
  });

  ROS_INFO("robot_sim: world '%s', %s output, real-time factor %g, seed %llu", world.name.c_str(),
           options.output.c_str(), options.real_time_factor,
           static_cast<unsigned long long>(config.seed));
  pacer.start(sim.time());
  // Steps end on a grid (no accumulated rounding); a reading due within a nanosecond of a
  // step's end (phase + k x period in floating point) belongs to that step.
  const double step_origin = sim.time();
  uint64_t steps = 0;
  uint64_t compass_handoff_timeouts = 0;
  updater.add("compass handoff", [&](diagnostic_updater::DiagnosticStatusWrapper& s) {
    s.summary(compass_handoff_timeouts == 0 ? diagnostic_msgs::DiagnosticStatus::OK
                                            : diagnostic_msgs::DiagnosticStatus::WARN,
              "the driver read each compass sentence at its measurement instant");
    s.add("timeouts (a sentence read later)", compass_handoff_timeouts);
  });
  while (ros::ok()) {
    if (paused) {
      rosgraph_msgs::Clock c;
      // Not 0 at the start: ROS time 0 means "no clock yet", and a driver that has not seen a
      // later /clock when the first readings come would drop them.
      c.clock = std::max(ros::Time(sim.time()), ros::Time(0, 1));
      clock.publish(c);
      if (emulators) emulators->poll();
      ros::spinOnce();
      ros::WallDuration(0.01).sleep();
      if (!paused) pacer.start(sim.time());
      continue;
    }
    const double t = step_origin + static_cast<double>(++steps) * options.clock_step;
    const uint64_t compass_sent =
        emulators ? emulators->stats(emu::Board::kCompass).messages_sent : 0;
    // Bytes left from before: no driver reads the compass (yet); do not wait for one.
    const bool compass_reader = emulators && emulators->unreadBytes(emu::Board::kCompass) == 0;
    // A reader keeps the encoder board's output near empty; without one it fills up.
    const bool encoder_reader = emulators && emulators->unreadBytes(emu::Board::kEncoders) < 1024;
    sim.advanceTo(t + 1e-9);
    // The clock first, then the bytes of the readings up to it: a driver that stamps on
    // arrival is then never shown a reading from its future.
    rosgraph_msgs::Clock c;
    c.clock = ros::Time(t);
    clock.publish(c);
    ros::spinOnce();
    if (emulators) {
      const bool compass = emulators->stats(emu::Board::kCompass).messages_sent != compass_sent;
      if (compass && compass_reader && options.compass_handoff > 0.0 &&
          !handOffCompass(*emulators, options.compass_handoff, encoder_reader))
        ++compass_handoff_timeouts;
      emulators->poll();
    }
    updater.update();
    if (!pacer.wait(t))
      ROS_WARN_THROTTLE(10.0, "robot_sim: cannot keep a real-time factor of %g",
                        options.real_time_factor);
    if (options.duration > 0.0 && t >= options.duration) {
      ROS_INFO("robot_sim: %g s simulated, real-time factor %.1f", t, pacer.achievedFactor(t));
      break;
    }
  }
  return 0;
}

}  // namespace
}  // namespace robot_sim

int main(int argc, char** argv) {
  ros::init(argc, argv, "robot_sim");
  try {
    return robot_sim::run();
  } catch (const std::exception& e) {
    ROS_FATAL("robot_sim: %s", e.what());
    // rosconsole's log4cxx backend here loses the last messages of a process that exits at
    // once: a configuration error must still be seen.
    std::fprintf(stderr, "robot_sim: %s\n", e.what());
    return 1;
  }
}
