// The robot_sim node: loads robot.yaml, sim.yaml, a world and a fault schedule, and runs the
// simulator in simulated time, publishing /clock at the chosen real-time factor. Output goes
// to the driver's board emulators on ptys (output: pty) or straight to the driver's topics
// (output: direct). Parameters: docs/simulator.md and config/sim.yaml.

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_srvs/Empty.h>
#include <sys/stat.h>

#include <memory>

#include "direct_topics.h"
#include "robot_driver/emulation/board_emulators.h"
#include "robot_sim/common/yaml_reader.h"
#include "robot_sim/sim/real_time_pacer.h"
#include "robot_sim/sim/simulator.h"
#include "sim_topics.h"

namespace robot_sim {
namespace {

namespace emu = robot_driver::emulation;

struct NodeOptions {
  std::string output = "direct";
  double real_time_factor = 1.0;
  double clock_step = 0.01;
  double duration = 0.0;
  std::string device_dir = "/tmp/robot_sim";
};

// sim.yaml's node section, then the node's private parameters on top.
NodeOptions nodeOptions(const std::string& config_file, const ros::NodeHandle& pnh) {
  NodeOptions o;
  if (!config_file.empty()) {
    const YamlReader node = YamlReader::loadFile(config_file).childOrEmpty("node");
    node.expectKeys({"output", "real_time_factor", "clock_step", "duration", "device_dir"});
    o.output = node.get<std::string>("output", o.output);
    o.real_time_factor = node.number("real_time_factor", o.real_time_factor, 0.0, 1e6);
    o.clock_step = node.number("clock_step", o.clock_step, 1e-4, 1.0);
    o.duration = node.number("duration", o.duration, 0.0, 1e9);
    o.device_dir = node.get<std::string>("device_dir", o.device_dir);
  }
  pnh.param("output", o.output, o.output);
  pnh.param("real_time_factor", o.real_time_factor, o.real_time_factor);
  pnh.param("clock_step", o.clock_step, o.clock_step);
  pnh.param("duration", o.duration, o.duration);
  pnh.param("device_dir", o.device_dir, o.device_dir);
  if (o.output != "direct" && o.output != "pty")
    throw std::runtime_error("~output must be direct or pty, not '" + o.output + "'");
  if (!(o.real_time_factor >= 0.0) || !(o.clock_step > 0.0) || !(o.duration >= 0.0))
    throw std::runtime_error(
        "~real_time_factor, ~clock_step and ~duration must be >= 0 (step > 0)");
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
  pnh.param<std::string>("config", config_file, "");
  pnh.param<std::string>("faults", faults_file, "");

  RobotDescription robot = loadRobotDescription(robot_file);
  // As the driver's ~frame_prefix and robot_urdf.py --prefix: every frame and joint name.
  pnh.param<std::string>("frame_prefix", robot.frame_prefix, "");
  SimConfig config =
      config_file.empty() ? defaultSimConfig(robot) : loadSimConfig(config_file, robot);
  int seed = -1;
  if (pnh.getParam("seed", seed) && seed >= 0) config.seed = static_cast<uint64_t>(seed);
  pnh.param("route", config.route_enabled, config.route_enabled);
  bool cameras = true;
  if (pnh.getParam("cameras", cameras) && !cameras) config.cameras.clear();
  const NodeOptions options = nodeOptions(config_file, pnh);
  WorldDescription world = loadWorld(world_dir);
  FaultSchedule faults = faults_file.empty() ? FaultSchedule() : FaultSchedule::load(faults_file);

  Simulator sim(robot, config, world, faults);
  const double variation = world.magnetic.variationDeg();

  std::unique_ptr<emu::BoardEmulators> emulators;
  std::unique_ptr<DirectTopics> direct;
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
    sim.setReadingSink(emulators.get());
    for (emu::Board b : emu::kAllBoards)
      ROS_INFO("robot_sim: %s board on %s (%s)", emu::boardName(b), eo.links[b].c_str(),
               emulators->devicePath(b).c_str());
  } else {
    DirectTopicsOptions d;
    d.deviation = config.compass.deviation;  // a perfectly calibrated "driver"
    d.variation_deg = variation;
    d.yaw_stddev = degToRad(config.compass.noise_stddev_deg);
    direct = std::make_unique<DirectTopics>(nh, robot, sim, d);
    sim.setReadingSink(direct.get());
  }
  SimTopics topics(nh, sim);
  sim.setObserver(&topics);
  ros::Publisher clock = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  // Paused, the clock stands still: a test subscribes (and waits for the driver) first.
  bool paused = false;
  pnh.param("paused", paused, paused);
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
  while (ros::ok()) {
    if (paused) {
      rosgraph_msgs::Clock c;
      c.clock = ros::Time(sim.time());
      clock.publish(c);
      if (emulators) emulators->poll();
      ros::spinOnce();
      ros::WallDuration(0.01).sleep();
      if (!paused) pacer.start(sim.time());
      continue;
    }
    const double t = sim.time() + options.clock_step;
    sim.advanceTo(t);
    // The clock first, then the bytes of the readings up to it: a driver that stamps on
    // arrival is then never shown a reading from its future.
    rosgraph_msgs::Clock c;
    c.clock = ros::Time(t);
    clock.publish(c);
    ros::spinOnce();
    if (emulators) emulators->poll();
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
    return 1;
  }
}
