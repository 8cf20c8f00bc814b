#include "robot_driver/emulation/reading_script.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace robot_driver {
namespace emulation {
namespace {

class LineReader {
 public:
  LineReader(const std::string& line, int number) : in_(line), number_(number) {}

  double number(const char* what) {
    std::string token = next(what);
    try {
      std::size_t used = 0;
      const double v = std::stod(token, &used);
      if (used != token.size() || !std::isfinite(v)) throw std::invalid_argument(token);
      return v;
    } catch (const std::logic_error&) {
      fail(std::string(what) + " '" + token + "' is not a number");
    }
  }
  // A range or "none" (no echo / no signal).
  bool range(const char* what, double* value) {
    std::string token = next(what);
    if (token == "none") return false;
    std::istringstream s(token);
    if (!(s >> *value) || !s.eof() || !(*value >= 0.0)) {
      fail(std::string(what) + " must be a non-negative number or 'none'");
    }
    return true;
  }
  int integer(const char* what, int low, int high) {
    const double v = number(what);
    if (v != std::floor(v) || v < low || v > high) {
      fail(std::string(what) + " must be an integer in [" + std::to_string(low) + ", " +
           std::to_string(high) + "]");
    }
    return static_cast<int>(v);
  }
  std::string next(const char* what) {
    std::string token;
    if (!(in_ >> token)) fail(std::string("missing ") + what);
    return token;
  }
  bool more() {
    in_ >> std::ws;
    return !in_.eof();
  }
  void end() {
    std::string extra;
    if (in_ >> extra) fail("unexpected '" + extra + "'");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("line " + std::to_string(number_) + ": " + what);
  }

 private:
  std::istringstream in_;
  int number_;
};

}  // namespace

std::vector<ScriptEntry> parseReadingScript(const std::string& text) {
  std::vector<ScriptEntry> entries;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    LineReader r(line, number);
    ScriptEntry e;
    e.time = r.number("time");
    if (e.time < 0.0) r.fail("time must not be negative");
    if (!entries.empty() && e.time < entries.back().time) r.fail("time goes backwards");
    const std::string device = r.next("device");
    if (device == "wheels") {
      WheelReading w;
      w.left_count = static_cast<uint16_t>(r.integer("left_count", 0, 65535));
      w.right_count = static_cast<uint16_t>(r.integer("right_count", 0, 65535));
      w.left_speed = r.number("left_speed");
      w.right_speed = r.number("right_speed");
      e.reading = w;
    } else if (device == "compass") {
      CompassReading c;
      c.magnetic_heading_deg = r.number("heading");
      e.reading = c;
    } else if (device == "sonar") {
      SonarReading s;
      s.transducer = static_cast<uint8_t>(r.integer("transducer", 0, 255));
      s.echo = r.range("range", &s.range);
      e.reading = s;
    } else if (device == "turret") {
      TurretReading t;
      t.turret = static_cast<uint8_t>(r.integer("turret", 0, 255));
      t.angle = r.number("angle");
      do {
        double range = 0.0;
        t.echo.push_back(r.range("range", &range));
        t.ranges.push_back(range);
      } while (r.more() && t.echo.size() < config::kMaxTurretReceivers);
      e.reading = t;
    } else if (device == "beacon") {
      BeaconReading b;
      b.receiver = static_cast<uint8_t>(r.integer("receiver", 0, 255));
      b.emitter = static_cast<uint8_t>(r.integer("emitter", 0, 255));
      b.valid = r.range("range", &b.range);
      e.reading = b;
    } else {
      r.fail("unknown device '" + device + "' (wheels, compass, sonar, turret, beacon)");
    }
    r.end();
    entries.push_back(e);
  }
  return entries;
}

std::vector<ScriptEntry> loadReadingScript(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  try {
    return parseReadingScript(text.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

std::vector<ScriptEntry> demoScript(const config::RobotDescription& robot, double seconds) {
  const double radius = 1.5, speed = 0.3, track = robot.wheels.track;
  const double omega = speed / radius;
  const double vl = speed - 0.5 * omega * track, vr = speed + 0.5 * omega * track;
  const double counts_per_m = robot.countsPerMetre();
  std::vector<ScriptEntry> out;
  const auto add = [&](double t, Reading r) { out.push_back({t, r}); };
  for (int i = 0; i * 0.05 <= seconds; ++i) {
    const double t = i * 0.05;
    WheelReading w;
    w.left_count = static_cast<uint16_t>(static_cast<int64_t>(std::llround(vl * t * counts_per_m)));
    w.right_count =
        static_cast<uint16_t>(static_cast<int64_t>(std::llround(vr * t * counts_per_m)));
    w.left_speed = vl;
    w.right_speed = vr;
    add(t, w);
    if (i % 20 == 0) {               // 1 Hz: compass and belt
      const double yaw = omega * t;  // starts facing east
      add(t,
          CompassReading{t, std::fmod(std::fmod(90.0 - yaw * 180.0 / M_PI, 360.0) + 360.0, 360.0)});
      const auto& belt = robot.sonar_belt.transducers;
      for (std::size_t k = 0; k < belt.size(); ++k) {
        SonarReading s;
        s.transducer = static_cast<uint8_t>(k);
        s.echo = std::cos(belt[k].yaw) > -0.9;  // nothing behind
        s.range = 1.0 + 0.25 * static_cast<double>(k % 12) + 0.2 * std::sin(t + k);
        add(t, s);
      }
    }
    if (i % 12 == 0) {  // ~1.67 Hz: the turrets sweep in 3-degree steps
      for (std::size_t k = 0; k < robot.turrets.units.size(); ++k) {
        TurretReading tr;
        tr.turret = static_cast<uint8_t>(k);
        tr.angle = std::fmod((i / 12) * robot.turrets.step_deg, 360.0) * M_PI / 180.0;
        for (std::size_t rx = 0; rx < robot.turrets.units[k].receivers.size(); ++rx) {
          tr.ranges.push_back(2.0 + 0.02 * static_cast<double>(rx));
          tr.echo.push_back(true);
        }
        add(t, tr);
      }
    }
    if (i % 30 == 0) {  // ~0.67 Hz: every receiver, two emitters
      for (std::size_t rx = 0; rx < robot.beacon_receivers.units.size(); ++rx) {
        for (uint8_t em = 0; em < 2; ++em) {
          BeaconReading b;
          b.receiver = static_cast<uint8_t>(rx);
          b.emitter = em;
          b.range = 5.0 + 2.0 * em + 0.3 * rx + std::sin(omega * t);
          b.valid = true;
          add(t, b);
        }
      }
    }
  }
  return out;
}

void deliver(const ScriptEntry& entry, double start_stamp, ReadingSink& sink) {
  const double stamp = start_stamp + entry.time;
  std::visit(
      [&](auto reading) {
        reading.stamp = stamp;
        using T = decltype(reading);
        if constexpr (std::is_same_v<T, WheelReading>) sink.onWheels(reading);
        if constexpr (std::is_same_v<T, CompassReading>) sink.onCompass(reading);
        if constexpr (std::is_same_v<T, SonarReading>) sink.onSonar(reading);
        if constexpr (std::is_same_v<T, TurretReading>) sink.onTurret(reading);
        if constexpr (std::is_same_v<T, BeaconReading>) sink.onBeacon(reading);
      },
      entry.reading);
}

}  // namespace emulation
}  // namespace robot_driver
