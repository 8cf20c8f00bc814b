// Bench tool: the four board emulators on ptys, replaying scripted readings in real time.
//   rosrun robot_driver board_emulators --robot ROBOT_YAML [--script FILE | --demo SECONDS]
//                       [--link-dir DIR] [--loop] [--compass-sentence HDG|HDM|HDT]
// ROBOT_YAML (config/robot.yaml) gives the turrets the sonar board accepts commands for and
// the sensors the demo reads.
// Prints each device's path; with --link-dir, also creates DIR/encoders, DIR/compass,
// DIR/sonar and DIR/beacons, so that `roslaunch launch/driver.launch` with port_dir:=DIR
// connects the driver to them. Commands from the driver are printed as they arrive.
#include <sys/stat.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <thread>
#include <variant>

#include "robot_driver/emulation/board_emulators.h"
#include "robot_driver/emulation/reading_script.h"

namespace {

std::atomic<bool> running{true};

using robot_driver::emulation::SonarPattern;

struct PrintingListener : robot_driver::emulation::BoardCommandListener {
  double left = 0.0, right = 0.0;
  void onWheelSpeeds(double l, double r) override {
    if (l != left || r != right) std::printf("motor board: wheel speeds %.3f %.3f m/s\n", l, r);
    left = l;
    right = r;
  }
  void onSonarMode(SonarPattern p, double max_range) override {
    std::printf("sonar board: pattern %d, max range %.2f m\n", static_cast<int>(p), max_range);
  }
  void onTurretReset(uint8_t t) override { std::printf("sonar board: reset turret %d\n", t); }
  void onTurretPointTo(uint8_t t, double a) override {
    std::printf("sonar board: turret %d to %.4f rad\n", t, a);
  }
};

double now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

int usage() {
  std::fprintf(stderr,
               "usage: board_emulators --robot ROBOT_YAML [--script FILE | --demo SECONDS] "
               "[--link-dir DIR] [--loop] [--compass-sentence HDG|HDM|HDT]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  namespace em = robot_driver::emulation;
  std::string script, link_dir, robot_file;
  double demo = 60.0;
  bool loop = false;
  em::EmulatorOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--robot" && has_value) {
      robot_file = argv[++i];
    } else if (a == "--script" && has_value) {
      script = argv[++i];
    } else if (a == "--demo" && has_value) {
      demo = std::atof(argv[++i]);
    } else if (a == "--link-dir" && has_value) {
      link_dir = argv[++i];
    } else if (a == "--loop") {
      loop = true;
    } else if (a == "--compass-sentence" && has_value) {
      const std::string s = argv[++i];
      if (s == "HDG") {
        options.compass_sentence = em::CompassSentence::kHdg;
      } else if (s == "HDM") {
        options.compass_sentence = em::CompassSentence::kHdm;
      } else if (s == "HDT") {
        options.compass_sentence = em::CompassSentence::kHdt;
      } else {
        return usage();
      }
    } else {
      return usage();
    }
  }
  if (robot_file.empty()) return usage();
  std::vector<em::ScriptEntry> entries;
  try {
    const auto robot = robot_driver::config::loadRobotDescription(robot_file);
    options.turret_step_deg = robot.turrets.step_deg;
    options.turrets = robot.turrets.units.size();
    entries = script.empty() ? em::demoScript(robot, demo) : em::loadReadingScript(script);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "board_emulators: %s\n", e.what());
    return 1;
  }
  if (entries.empty()) {
    std::fprintf(stderr, "board_emulators: the script has no readings\n");
    return 1;
  }
  if (!link_dir.empty()) {
    ::mkdir(link_dir.c_str(), 0755);
    for (em::Board b : em::kAllBoards) options.links[b] = link_dir + "/" + em::boardName(b);
  }
  std::signal(SIGINT, [](int) { running = false; });
  std::signal(SIGTERM, [](int) { running = false; });

  PrintingListener listener;
  em::BoardEmulators emulators(&listener, options);
  for (em::Board b : em::kAllBoards) {
    std::printf("%-8s %s%s%s\n", em::boardName(b), emulators.devicePath(b).c_str(),
                link_dir.empty() ? "" : "  ->  ", link_dir.empty() ? "" : options.links[b].c_str());
  }
  std::fflush(stdout);

  // With --loop, each pass continues the wheel counters where the previous one ended, as a
  // robot that keeps driving would, so the driver sees no jump.
  std::vector<const em::WheelReading*> wheels;
  for (const auto& e : entries) {
    if (const auto* w = std::get_if<em::WheelReading>(&e.reading)) wheels.push_back(w);
  }
  uint16_t left_offset = 0, right_offset = 0;
  double start = now();
  std::size_t next = 0;
  while (running) {
    const double elapsed = now() - start;
    while (next < entries.size() && entries[next].time <= elapsed) {
      em::ScriptEntry e = entries[next++];
      if (auto* w = std::get_if<em::WheelReading>(&e.reading)) {
        w->left_count = static_cast<uint16_t>(w->left_count + left_offset);
        w->right_count = static_cast<uint16_t>(w->right_count + right_offset);
      }
      em::deliver(e, start, emulators);
    }
    emulators.poll();
    if (next == entries.size()) {
      if (!loop) break;
      if (wheels.size() >= 2) {
        // Next pass: first reading = last + one step of the first interval.
        const auto step = [](uint16_t a, uint16_t b) { return static_cast<uint16_t>(b - a); };
        left_offset = static_cast<uint16_t>(
            left_offset + step(wheels.front()->left_count, wheels.back()->left_count) +
            step(wheels[0]->left_count, wheels[1]->left_count));
        right_offset = static_cast<uint16_t>(
            right_offset + step(wheels.front()->right_count, wheels.back()->right_count) +
            step(wheels[0]->right_count, wheels[1]->right_count));
      }
      start += entries.back().time + 0.05;
      next = 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // Let the driver read the last bytes.
  for (int i = 0; i < 20; ++i) {
    emulators.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return 0;
}
