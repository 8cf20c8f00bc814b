#pragma once
// The one YAML reader of the workspace (the driver's robot.yaml and beacons.yaml, its ROS
// parameters, and every robot_sim file): typed access to yaml-cpp nodes whose errors name
// the file and the key path, "robot.yaml: wheels.radius must be a positive number".
//
// Strict: a value of the wrong type is an error (an integer key given 2.5, a flag given 1,
// a number given a list), never a silent default; expectKeys rejects keys the reader does
// not know, so a misspelt key is not silently ignored either.

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace robot_driver {
namespace config {

class YamlReader {
 public:
  // file: where the node came from (a path, or "" when it has none); path: the node's key
  // path within it; separator: joins key paths ('.' for files, '/' for ROS parameters).
  explicit YamlReader(YAML::Node node, std::string file = "", std::string path = "",
                      char separator = '.');
  YamlReader(const YamlReader&) = default;
  // Rebinds: YAML::Node's own assignment would overwrite the node it refers to.
  YamlReader& operator=(const YamlReader& other);
  // Throws std::runtime_error naming the file if it cannot be read or parsed.
  static YamlReader loadFile(const std::string& path);
  // Parses YAML text; `what` names it in errors ("robot description").
  static YamlReader parse(const std::string& text, const std::string& what);

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  bool has(const std::string& key) const { return node_.IsMap() && node_[key]; }

  // The keys of this map that are not in `known` (empty for a null node).
  std::vector<std::string> unknownKeys(const std::vector<std::string>& known) const;
  // Throws for a key not in `known`, or when the node is neither a map nor null.
  void expectKeys(const std::vector<std::string>& known) const;

  YamlReader child(const std::string& key) const;  // required
  // The child, or an empty map when absent or null (its defaults apply).
  YamlReader childOrEmpty(const std::string& key) const;
  std::vector<YamlReader> sequence(const std::string& key) const;  // absent or null: empty
  // A required list of exactly `expected` entries.
  std::vector<YamlReader> sequence(const std::string& key, std::size_t expected) const;
  bool isSequence() const { return node_.IsSequence(); }
  std::size_t size() const { return node_.size(); }
  YamlReader at(std::size_t i) const;

  template <typename T>
  T get(const std::string& key) const {
    if (!has(key)) fail(key, "is missing");
    return convert<T>(key);
  }
  template <typename T>
  T get(const std::string& key, const T& fallback) const {
    return has(key) ? convert<T>(key) : fallback;
  }
  // A finite number (required or with a default), checked against [low, high].
  double number(const std::string& key, double low = -INFINITY, double high = INFINITY) const;
  double number(const std::string& key, double fallback, double low, double high) const;
  double positive(const std::string& key) const;  // required, finite, > 0
  double positive(const std::string& key, double fallback) const;
  double nonNegative(const std::string& key, double fallback) const;  // finite, >= 0
  double finite(const std::string& key) const;                        // required, finite

  // The full name of a key of this node: "file: wheels.radius".
  std::string name(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  // An error about this node as a whole: "file: sonar_belt: message".
  std::runtime_error error(const std::string& message) const;

 private:
  template <typename T>
  T convert(const std::string& key) const {
    const YAML::Node n = node_[key];
    try {
      if constexpr (std::is_same_v<T, std::string>) {
        // yaml-cpp reads a null value as the string "null".
        if (!n.IsScalar()) throw YAML::Exception(YAML::Mark(), "not a scalar");
      }
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(key, "has the wrong type (expected " + typeName<T>() + ")");
    }
  }
  template <typename T>
  static std::string typeName() {
    if constexpr (std::is_same_v<T, bool>) return "true or false";
    if constexpr (std::is_floating_point_v<T>) return "a number";
    if constexpr (std::is_integral_v<T>) return "an integer";
    if constexpr (std::is_same_v<T, std::string>) return "a string";
    return "a list or map of the documented form";
  }
  std::string join(const std::string& key) const;
  double checked(const std::string& key, double value, double low, double high) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  char separator_;
};

}  // namespace config
}  // namespace robot_driver
