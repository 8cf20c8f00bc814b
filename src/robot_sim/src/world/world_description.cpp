#include "robot_sim/world/world_description.h"

#include "robot_driver/config/beacon_map.h"
#include "robot_driver/config/yaml_reader.h"
#include "robot_sim/grid/map_file.h"

namespace robot_sim {

using robot_driver::config::YamlReader;
namespace {

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string resolve(const std::string& folder, const std::string& path) {
  return !path.empty() && path[0] == '/' ? path : folder + "/" + path;
}

Eigen::Vector2d point(const YamlReader& r, const YAML::Node& node) {
  if (!node.IsSequence() || node.size() != 2) throw r.error("a path point must be [x, y]");
  try {
    return {node[0].as<double>(), node[1].as<double>()};
  } catch (const YAML::Exception&) {
    throw r.error("a path point must be [x, y]");
  }
}

MovingObstacleSpec movingObstacle(const YamlReader& r) {
  r.expectKeys({"name", "shape", "radius", "length", "width", "height", "speed", "mode",
                "start_time", "path"});
  MovingObstacleSpec s;
  s.name = r.get<std::string>("name");
  const std::string shape = r.get<std::string>("shape", "circle");
  if (shape == "circle")
    s.shape = MovingObstacleSpec::Shape::kCircle;
  else if (shape == "box")
    s.shape = MovingObstacleSpec::Shape::kBox;
  else
    throw r.error("shape must be circle or box, not '" + shape + "'");
  s.radius = r.number("radius", s.radius, 0.01, 10.0);
  s.length = r.number("length", s.length, 0.01, 20.0);
  s.width = r.number("width", s.width, 0.01, 20.0);
  s.height = r.number("height", s.height, 0.01, 20.0);
  s.speed = r.number("speed", s.speed, 0.0, 20.0);
  s.start_time = r.number("start_time", 0.0, 0.0, 1e7);
  const std::string mode = r.get<std::string>("mode", "pingpong");
  if (mode == "loop")
    s.mode = MovingObstacleSpec::Mode::kLoop;
  else if (mode == "pingpong")
    s.mode = MovingObstacleSpec::Mode::kPingPong;
  else if (mode == "once")
    s.mode = MovingObstacleSpec::Mode::kOnce;
  else
    throw r.error("mode must be loop, pingpong or once, not '" + mode + "'");
  if (!r.has("path") || !r.node()["path"].IsSequence())
    throw r.error("needs a path: [[x, y], ...]");
  for (const auto& p : r.node()["path"]) s.path.push_back(point(r, p));
  if (s.path.empty()) throw r.error("empty path");
  return s;
}

}  // namespace

std::vector<BeaconEmitter> loadBeacons(const std::string& path) {
  // The driver reads the same file: its parser is the one that decides what is valid.
  const robot_driver::config::BeaconMap map = robot_driver::config::loadBeaconMap(path);
  if (map.frame != "map")
    throw std::runtime_error(path + ": emitters must be given in the map frame");
  std::vector<BeaconEmitter> emitters;
  for (const auto& e : map.emitters) emitters.push_back({e.name, {e.x, e.y, e.z}});
  return emitters;
}

WorldDescription loadWorld(const std::string& folder_or_file) {
  const std::string file =
      endsWith(folder_or_file, ".yaml") ? folder_or_file : folder_or_file + "/world.yaml";
  const std::string folder = folderOf(file);
  const YamlReader doc = YamlReader::loadFile(file);
  doc.expectKeys({"name", "description", "map", "prior", "beacons", "wall_height", "start",
                  "magnetic", "moving_obstacles", "route"});
  WorldDescription w;
  w.folder = folder;
  const auto slash = folder.find_last_of('/');
  w.name =
      doc.get<std::string>("name", slash == std::string::npos ? folder : folder.substr(slash + 1));
  w.description = doc.get<std::string>("description", "");
  w.map_yaml = resolve(folder, doc.get<std::string>("map", "map.yaml"));
  w.prior_yaml = resolve(folder, doc.get<std::string>("prior", "prior.yaml"));
  w.truth = loadMapYaml(w.map_yaml);
  w.prior = loadMapYaml(w.prior_yaml);
  w.emitters = loadBeacons(resolve(folder, doc.get<std::string>("beacons", "beacons.yaml")));
  w.wall_height = doc.number("wall_height", w.wall_height, 0.1, 100.0);

  const YamlReader start = doc.child("start");
  start.expectKeys({"x", "y", "yaw_deg"});
  w.start = {start.number("x"), start.number("y"),
             degToRad(start.number("yaw_deg", 0.0, -360.0, 360.0))};

  const YamlReader mag = doc.childOrEmpty("magnetic");
  mag.expectKeys({"variation_deg", "disturbances"});
  std::vector<MagneticDisturbance> zones;
  for (const auto& z : mag.sequence("disturbances")) {
    z.expectKeys({"name", "x", "y", "radius", "peak_deg"});
    zones.push_back({z.get<std::string>("name", "zone"),
                     {z.number("x"), z.number("y")},
                     z.number("radius", 0.01, 1e4),
                     z.number("peak_deg", -180.0, 180.0)});
  }
  w.magnetic = MagneticField(mag.number("variation_deg", 0.0, -180.0, 180.0), zones);

  for (const auto& o : doc.sequence("moving_obstacles"))
    w.moving_obstacles.push_back(movingObstacle(o));

  const YamlReader route = doc.childOrEmpty("route");
  w.route.loop = route.get<bool>("loop", false);
  const double default_speed = route.number("speed", 0.5, 0.01, 20.0);
  route.expectKeys({"loop", "speed", "waypoints"});
  for (const auto& p : route.sequence("waypoints")) {
    p.expectKeys({"x", "y", "speed", "wait"});
    w.route.waypoints.push_back({{p.number("x"), p.number("y")},
                                 p.number("speed", default_speed, 0.01, 20.0),
                                 p.number("wait", 0.0, 0.0, 1e6)});
  }

  if (w.truth.occupied(w.truth.geometry().cellAt(w.start.position())) ||
      !w.truth.geometry().contains(w.truth.geometry().cellAt(w.start.position())))
    throw doc.error("the start pose is not on a free cell of the map");
  return w;
}

}  // namespace robot_sim
