#pragma once
// Scripted device readings for bench tests without the simulator: a text file with one
// reading per line, replayed in real time into any ReadingSink (the board emulators).
//
//   # time_s  device   fields                                        ('#' starts a comment)
//   0.00      wheels   left_count right_count left_speed right_speed  (raw counts, m/s)
//   1.00      compass  magnetic_heading_deg
//   1.00      sonar    transducer range_m|none
//   0.60      turret   turret angle_rad range_m|none ...     (one per receiver, 1-8)
//   1.50      beacon   receiver emitter range_m|none
//
// Times are seconds from the start of the script, in non-decreasing order.

#include <string>
#include <variant>
#include <vector>

#include "robot_driver/config/robot_description.h"
#include "robot_driver/emulation/device_readings.h"

namespace robot_driver {
namespace emulation {

using Reading =
    std::variant<WheelReading, CompassReading, SonarReading, TurretReading, BeaconReading>;

struct ScriptEntry {
  double time = 0.0;
  Reading reading;
};

// Throws std::runtime_error("line N: ...") on a malformed line.
std::vector<ScriptEntry> parseReadingScript(const std::string& text);
std::vector<ScriptEntry> loadReadingScript(const std::string& path);

// A plausible run of `robot` for `seconds`: it drives a circle of radius 1.5 m at 0.3 m/s
// among walls, with a reading of every transducer, turret receiver and beacon receiver the
// description lists, at the thesis robot's rates (wheels 20 Hz, compass 1 Hz, belt 1 Hz,
// turrets 1.67 Hz, beacons 0.67 Hz). Counts wrap as on the real counters.
std::vector<ScriptEntry> demoScript(const config::RobotDescription& robot, double seconds);

// Hands `entry` to the sink with stamp = start_stamp + entry.time.
void deliver(const ScriptEntry& entry, double start_stamp, ReadingSink& sink);

}  // namespace emulation
}  // namespace robot_driver
