#pragma once
// Typed access to yaml-cpp nodes with errors that name the key path ("wheels.radius").

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace robot_driver {
namespace config {

class YamlReader {
 public:
  YamlReader(YAML::Node node, std::string path) : node_(std::move(node)), path_(std::move(path)) {}

  YamlReader child(const std::string& key) const {
    const YAML::Node n = node_[key];
    if (!n) fail(key, "is missing");
    return YamlReader(n, join(key));
  }
  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }

  template <typename T>
  T get(const std::string& key) const {
    const YAML::Node n = node_[key];
    if (!n) fail(key, "is missing");
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(key, "has the wrong type");
    }
  }
  template <typename T>
  T get(const std::string& key, const T& fallback) const {
    return has(key) ? get<T>(key) : fallback;
  }
  double positive(const std::string& key) const {
    const double v = get<double>(key);
    if (!(v > 0.0) || !std::isfinite(v)) fail(key, "must be a positive number");
    return v;
  }
  double finite(const std::string& key) const {
    const double v = get<double>(key);
    if (!std::isfinite(v)) fail(key, "must be a finite number");
    return v;
  }
  std::size_t size() const { return node_.size(); }
  YamlReader at(std::size_t i) const {
    return YamlReader(node_[i], path_ + "[" + std::to_string(i) + "]");
  }
  bool isSequence() const { return node_.IsSequence(); }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw std::runtime_error(join(key) + " " + what);
  }

 private:
  std::string join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  YAML::Node node_;
  std::string path_;
};

}  // namespace config
}  // namespace robot_driver
