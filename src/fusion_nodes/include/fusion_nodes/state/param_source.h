#pragma once
// Where a state-fusion node and its logical sensor read their parameters from: the ROS
// parameter server (the nodelets, RosParamSource) or a block of a YAML file (the offline bag
// tool, YamlParamSource). One reader (state_node_params.cpp, the sensors' onInitialize) with the
// same keys, defaults and checks serves both.

#include <ros/node_handle.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fusion_nodes {

class ParamSource {
 public:
  enum class Shape { kMissing, kScalar, kList, kMap };

  virtual ~ParamSource() = default;
  // The full name of `key`, for error messages.
  virtual std::string resolve(const std::string& key) const = 0;
  virtual Shape shape(const std::string& key) const = 0;
  // Typed reads: false when the key is missing or holds another type (as
  // ros::NodeHandle::getParam; an integer reads as a double).
  virtual bool get(const std::string& key, std::string* value) const = 0;
  virtual bool get(const std::string& key, double* value) const = 0;
  virtual bool get(const std::string& key, bool* value) const = 0;
  // The elements of a list (nothing for an element that is not a number).
  virtual std::vector<std::optional<double>> numberList(const std::string& key) const = 0;
  // The entries of a map (nothing for a value that is not a number).
  virtual std::vector<std::pair<std::string, std::optional<double>>> numberMap(
      const std::string& key) const = 0;
  // The namespace `ns` below this one (a sensor's ~sensor).
  virtual std::unique_ptr<ParamSource> child(const std::string& ns) const = 0;

  bool has(const std::string& key) const { return shape(key) != Shape::kMissing; }
  std::string param(const std::string& key, const std::string& fallback) const {
    std::string v;
    return get(key, &v) ? v : fallback;
  }
  std::string param(const std::string& key, const char* fallback) const {
    return param(key, std::string(fallback));
  }
  double param(const std::string& key, double fallback) const {
    double v = 0.0;
    return get(key, &v) ? v : fallback;
  }
  bool param(const std::string& key, bool fallback) const {
    bool v = false;
    return get(key, &v) ? v : fallback;
  }
};

// The ROS parameter server below a node handle's namespace.
class RosParamSource : public ParamSource {
 public:
  explicit RosParamSource(ros::NodeHandle nh) : nh_(std::move(nh)) {}
  std::string resolve(const std::string& key) const override { return nh_.resolveName(key); }
  Shape shape(const std::string& key) const override;
  bool get(const std::string& key, std::string* value) const override;
  bool get(const std::string& key, double* value) const override;
  bool get(const std::string& key, bool* value) const override;
  std::vector<std::optional<double>> numberList(const std::string& key) const override;
  std::vector<std::pair<std::string, std::optional<double>>> numberMap(
      const std::string& key) const override;
  std::unique_ptr<ParamSource> child(const std::string& ns) const override;
  const ros::NodeHandle& nodeHandle() const { return nh_; }

 private:
  ros::NodeHandle nh_;
};

// A YAML map (a node's block of state_fusion_nodes.yaml) named `name` (for messages, e.g.
// "/fusion/imu"). Keys are paths ("sensor/type"); YAML merge keys (<<: *defaults) are followed,
// as rosparam does when it loads the file.
class YamlParamSource : public ParamSource {
 public:
  YamlParamSource(YAML::Node block, std::string name)
      : block_(std::move(block)), name_(std::move(name)) {}
  std::string resolve(const std::string& key) const override { return name_ + "/" + key; }
  Shape shape(const std::string& key) const override;
  bool get(const std::string& key, std::string* value) const override;
  bool get(const std::string& key, double* value) const override;
  bool get(const std::string& key, bool* value) const override;
  std::vector<std::optional<double>> numberList(const std::string& key) const override;
  std::vector<std::pair<std::string, std::optional<double>>> numberMap(
      const std::string& key) const override;
  std::unique_ptr<ParamSource> child(const std::string& ns) const override;

  // The value at a path, merge keys followed; an undefined node when missing.
  static YAML::Node lookup(const YAML::Node& map, const std::string& path);
  // The keys of a map with its merged maps' (own keys first, in document order).
  static std::vector<std::string> keys(const YAML::Node& map);
  // Sets the value at a path in `map`, creating maps on the way; a map reached through a merge
  // key is copied into `map` first, so that the merged map and its other users are unchanged
  // (as a <param> over a rosparam-loaded block).
  static void set(YAML::Node map, const std::string& path, const YAML::Node& value);

 private:
  YAML::Node block_;
  std::string name_;
};

}  // namespace fusion_nodes
