#pragma once
// A world's beacons.yaml (docs/INTERFACES.md): the fixed ultrasonic emitters.

#include <string>
#include <vector>

namespace robot_driver {
namespace config {

struct Emitter {
  std::string name;
  double x = 0.0, y = 0.0, z = 0.0;  // m, in `frame`
};

struct BeaconMap {
  std::string frame = "map";
  std::vector<Emitter> emitters;
};

// Throw std::runtime_error for a missing or malformed file (no emitters, duplicate names,
// non-finite coordinates).
BeaconMap parseBeaconMap(const std::string& yaml_text);
BeaconMap loadBeaconMap(const std::string& path);

}  // namespace config
}  // namespace robot_driver
