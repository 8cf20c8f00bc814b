#pragma once
// A YAML node with its place in its file, so that every error names the file and the key:
// "robot.yaml: sonar_belt.transducers[3].yaw_deg: expected a number".

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace robot_sim {

class YamlReader {
 public:
  YamlReader(YAML::Node node, std::string context) : node_(node), context_(std::move(context)) {}
  // Throws std::runtime_error if the file cannot be read or parsed.
  static YamlReader loadFile(const std::string& path);

  const std::string& context() const { return context_; }
  const YAML::Node& node() const { return node_; }
  bool has(const std::string& key) const { return node_.IsMap() && node_[key]; }
  std::runtime_error error(const std::string& message) const {
    return std::runtime_error(context_ + ": " + message);
  }

  // Throws for a key not in `known`: a misspelt parameter is an error, not a silent default.
  void expectKeys(const std::vector<std::string>& known) const;

  YamlReader child(const std::string& key) const;  // required
  // The child, or an empty map when absent (its defaults apply).
  YamlReader childOrEmpty(const std::string& key) const;
  std::vector<YamlReader> sequence(const std::string& key) const;  // absent: empty

  template <typename T>
  T get(const std::string& key) const {
    if (!has(key)) throw error("missing key '" + key + "'");
    return convert<T>(key);
  }
  template <typename T>
  T get(const std::string& key, const T& fallback) const {
    return has(key) ? convert<T>(key) : fallback;
  }
  // A finite number (required or with a default), checked against [low, high].
  double number(const std::string& key, double low = -INFINITY, double high = INFINITY) const;
  double number(const std::string& key, double fallback, double low, double high) const;

 private:
  template <typename T>
  T convert(const std::string& key) const {
    try {
      return node_[key].as<T>();
    } catch (const YAML::Exception&) {
      throw error("bad value for '" + key + "'");
    }
  }
  double checked(const std::string& key, double value, double low, double high) const;

  YAML::Node node_;
  std::string context_;
};

}  // namespace robot_sim
