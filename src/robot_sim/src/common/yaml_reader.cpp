#include "robot_sim/common/yaml_reader.h"

#include <algorithm>
#include <sstream>

namespace robot_sim {

YamlReader YamlReader::loadFile(const std::string& path) {
  try {
    return YamlReader(YAML::LoadFile(path), path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

void YamlReader::expectKeys(const std::vector<std::string>& known) const {
  if (!node_.IsMap()) {
    if (node_.IsNull()) return;
    throw error("must be a map of keys");
  }
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw error("unknown key '" + key + "' (known: " + list + ")");
    }
  }
}

YamlReader YamlReader::child(const std::string& key) const {
  if (!has(key)) throw error("missing key '" + key + "'");
  return YamlReader(node_[key], context_ + "." + key);
}

YamlReader YamlReader::childOrEmpty(const std::string& key) const {
  if (!has(key) || node_[key].IsNull())
    return YamlReader(YAML::Node(YAML::NodeType::Map), context_ + "." + key);
  return YamlReader(node_[key], context_ + "." + key);
}

std::vector<YamlReader> YamlReader::sequence(const std::string& key) const {
  std::vector<YamlReader> items;
  if (!has(key) || node_[key].IsNull()) return items;
  const YAML::Node seq = node_[key];
  if (!seq.IsSequence()) throw error("'" + key + "' must be a list");
  for (std::size_t i = 0; i < seq.size(); ++i)
    items.emplace_back(seq[i], context_ + "." + key + "[" + std::to_string(i) + "]");
  return items;
}

double YamlReader::checked(const std::string& key, double value, double low, double high) const {
  if (!std::isfinite(value)) throw error("'" + key + "' must be a finite number");
  if (value < low || value > high) {
    std::ostringstream s;
    s << "'" << key << "' = " << value << " is outside [" << low << ", " << high << "]";
    throw error(s.str());
  }
  return value;
}

double YamlReader::number(const std::string& key, double low, double high) const {
  return checked(key, get<double>(key), low, high);
}

double YamlReader::number(const std::string& key, double fallback, double low, double high) const {
  return checked(key, get<double>(key, fallback), low, high);
}

}  // namespace robot_sim
