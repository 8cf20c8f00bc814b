#include "robot_sim/faults/fault_schedule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "robot_driver/config/yaml_reader.h"

namespace robot_sim {

using robot_driver::config::YamlReader;

const char* toString(FaultType type) {
  switch (type) {
    case FaultType::kSilent:
      return "silent";
    case FaultType::kStuck:
      return "stuck";
    case FaultType::kBias:
      return "bias";
    case FaultType::kNoisy:
      return "noisy";
    case FaultType::kLinkCut:
      return "link_cut";
  }
  return "?";
}

const char* toString(LinkDirection direction) {
  switch (direction) {
    case LinkDirection::kBoth:
      return "both";
    case LinkDirection::kIncoming:
      return "incoming";
    case LinkDirection::kOutgoing:
      return "outgoing";
  }
  return "?";
}

FaultSchedule::FaultSchedule(std::vector<Fault> faults) : faults_(std::move(faults)) {
  for (const auto& f : faults_) {
    const std::string what = "fault on '" + f.sensor + "': ";
    if (f.sensor.empty()) throw std::invalid_argument("a fault needs a sensor name");
    if (!std::isfinite(f.start) || !std::isfinite(f.end) || !(f.end > f.start))
      throw std::invalid_argument(what + "needs finite start < end");
    if (!std::isfinite(f.value)) throw std::invalid_argument(what + "value must be finite");
    if (f.type == FaultType::kNoisy && f.value < 0.0)
      throw std::invalid_argument(what + "noise must be >= 0");
  }
}

FaultSchedule FaultSchedule::load(const std::string& path) {
  const YamlReader doc = YamlReader::loadFile(path);
  doc.expectKeys({"faults"});
  std::vector<Fault> faults;
  for (const auto& item : doc.sequence("faults")) {
    item.expectKeys({"sensor", "type", "start", "end", "value", "direction"});
    Fault f;
    f.sensor = item.get<std::string>("sensor");
    const std::string type = item.get<std::string>("type");
    if (type == "silent")
      f.type = FaultType::kSilent;
    else if (type == "stuck")
      f.type = FaultType::kStuck;
    else if (type == "bias")
      f.type = FaultType::kBias;
    else if (type == "noisy")
      f.type = FaultType::kNoisy;
    else if (type == "link_cut")
      f.type = FaultType::kLinkCut;
    else
      throw item.error("type must be silent, stuck, bias, noisy or link_cut, not '" + type + "'");
    f.start = item.number("start", 0.0, 1e9);
    f.end = item.number("end", 0.0, 1e9);
    if (!(f.end > f.start)) throw item.error("end must be after start");
    const bool needs_value = f.type == FaultType::kBias || f.type == FaultType::kNoisy;
    f.value = needs_value ? item.number("value") : item.number("value", 0.0, -1e9, 1e9);
    if (f.type == FaultType::kNoisy && f.value < 0.0) throw item.error("noise must be >= 0");
    const std::string dir = item.get<std::string>("direction", "both");
    if (dir == "both")
      f.direction = LinkDirection::kBoth;
    else if (dir == "incoming")
      f.direction = LinkDirection::kIncoming;
    else if (dir == "outgoing")
      f.direction = LinkDirection::kOutgoing;
    else
      throw item.error("direction must be both, incoming or outgoing");
    faults.push_back(f);
  }
  try {
    return FaultSchedule(std::move(faults));
  } catch (const std::invalid_argument& e) {
    throw doc.error(e.what());
  }
}

void FaultSchedule::validate(const std::set<std::string>& sensors,
                             const std::set<std::string>& links) const {
  for (const auto& f : faults_) {
    const auto& known = f.type == FaultType::kLinkCut ? links : sensors;
    if (!known.count(f.sensor)) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw std::invalid_argument(std::string("fault ") + toString(f.type) + " on unknown " +
                                  (f.type == FaultType::kLinkCut ? "link" : "sensor") + " '" +
                                  f.sensor + "' (known: " + list + ")");
    }
  }
}

FaultEffect FaultSchedule::effect(const std::vector<std::string>& names, double t) const {
  FaultEffect e;
  double variance = 0.0;
  for (const auto& f : faults_) {
    if (f.type == FaultType::kLinkCut || !f.activeAt(t)) continue;
    if (std::find(names.begin(), names.end(), f.sensor) == names.end()) continue;
    switch (f.type) {
      case FaultType::kSilent:
        e.silent = true;
        break;
      case FaultType::kStuck:
        e.stuck = true;
        break;
      case FaultType::kBias:
        e.bias += f.value;
        break;
      case FaultType::kNoisy:
        variance += f.value * f.value;
        break;
      case FaultType::kLinkCut:
        break;
    }
  }
  e.noise_stddev = std::sqrt(variance);
  return e;
}

std::vector<Fault> FaultSchedule::activeAt(double t) const {
  std::vector<Fault> active;
  for (const auto& f : faults_)
    if (f.activeAt(t)) active.push_back(f);
  return active;
}

std::vector<LinkState> FaultSchedule::links(const std::vector<std::string>& names, double t) const {
  std::vector<LinkState> states;
  for (const auto& name : names) {
    LinkState s{name, true, true};
    for (const auto& f : faults_) {
      if (f.type != FaultType::kLinkCut || f.sensor != name || !f.activeAt(t)) continue;
      if (f.direction != LinkDirection::kOutgoing) s.incoming_up = false;
      if (f.direction != LinkDirection::kIncoming) s.outgoing_up = false;
    }
    states.push_back(s);
  }
  return states;
}

std::vector<double> FaultSchedule::transitions() const {
  std::vector<double> times;
  for (const auto& f : faults_) {
    times.push_back(f.start);
    times.push_back(f.end);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

}  // namespace robot_sim
