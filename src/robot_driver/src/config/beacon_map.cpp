#include "robot_driver/config/beacon_map.h"

#include <fstream>
#include <set>
#include <sstream>

#include "robot_driver/config/yaml_reader.h"

namespace robot_driver {
namespace config {

BeaconMap parseBeaconMap(const std::string& yaml_text) {
  const YamlReader r = YamlReader::parse(yaml_text, "beacon map");
  r.expectKeys({"frame", "emitters"});
  BeaconMap map;
  map.frame = r.get<std::string>("frame", "map");
  const YamlReader emitters = r.child("emitters");
  if (!emitters.isSequence() || emitters.size() == 0) {
    r.fail("emitters", "must list at least one emitter");
  }
  if (emitters.size() > 255) r.fail("emitters", "lists more than 255 emitters");
  std::set<std::string> names;
  for (std::size_t i = 0; i < emitters.size(); ++i) {
    const YamlReader e = emitters.at(i);
    e.expectKeys({"name", "x", "y", "z"});
    Emitter em{e.get<std::string>("name"), e.finite("x"), e.finite("y"), e.finite("z")};
    if (!names.insert(em.name).second) e.fail("name", "repeats emitter '" + em.name + "'");
    map.emitters.push_back(em);
  }
  return map;
}

BeaconMap loadBeaconMap(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read beacon map " + path);
  std::stringstream text;
  text << in.rdbuf();
  try {
    return parseBeaconMap(text.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace config
}  // namespace robot_driver
