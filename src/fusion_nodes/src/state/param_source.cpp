#include "fusion_nodes/state/param_source.h"

#include <XmlRpcValue.h>

#include <algorithm>
#include <stdexcept>

namespace fusion_nodes {
namespace {

std::optional<double> xmlNumber(XmlRpc::XmlRpcValue& v) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) return static_cast<int>(v);
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) return static_cast<double>(v);
  return std::nullopt;
}

// A YAML scalar as a number, as rosparam would load it (a quoted or non-numeric string is not).
std::optional<double> yamlNumber(const YAML::Node& v) {
  if (!v.IsScalar() || v.Tag() == "!") return std::nullopt;
  double d = 0.0;
  if (!YAML::convert<double>::decode(v, d)) return std::nullopt;
  return d;
}

// YAML 1.1 booleans as rosparam (PyYAML) reads them; yaml-cpp would also take y and n.
std::optional<bool> yamlBool(const YAML::Node& v) {
  if (!v.IsScalar() || v.Tag() == "!") return std::nullopt;
  static const char* const kTrue[] = {"true", "True", "TRUE", "yes", "Yes",
                                      "YES",  "on",   "On",   "ON"};
  static const char* const kFalse[] = {"false", "False", "FALSE", "no", "No",
                                       "NO",    "off",   "Off",   "OFF"};
  for (const char* t : kTrue) {
    if (v.Scalar() == t) return true;
  }
  for (const char* f : kFalse) {
    if (v.Scalar() == f) return false;
  }
  return std::nullopt;
}

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  while (start <= path.size()) {
    const auto slash = path.find('/', start);
    const auto end = slash == std::string::npos ? path.size() : slash;
    if (end > start) parts.push_back(path.substr(start, end - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return parts;
}

// One key of a map, its own first, then its merged maps' (<<: a map or a list of maps).
YAML::Node member(const YAML::Node& map, const std::string& key) {
  if (!map.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  for (const auto& entry : map) {
    if (entry.first.Scalar() == key) return entry.second;
  }
  for (const auto& entry : map) {
    if (entry.first.Scalar() != "<<") continue;
    if (entry.second.IsMap()) return member(entry.second, key);
    if (entry.second.IsSequence()) {
      for (const auto& merged : entry.second) {
        YAML::Node v = member(merged, key);
        if (v.IsDefined()) return v;
      }
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

}  // namespace

ParamSource::Shape RosParamSource::shape(const std::string& key) const {
  XmlRpc::XmlRpcValue v;
  if (!nh_.getParam(key, v)) return Shape::kMissing;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeArray) return Shape::kList;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeStruct) return Shape::kMap;
  return Shape::kScalar;
}

bool RosParamSource::get(const std::string& key, std::string* value) const {
  return nh_.getParam(key, *value);
}
bool RosParamSource::get(const std::string& key, double* value) const {
  return nh_.getParam(key, *value);
}
bool RosParamSource::get(const std::string& key, bool* value) const {
  return nh_.getParam(key, *value);
}

std::vector<std::optional<double>> RosParamSource::numberList(const std::string& key) const {
  XmlRpc::XmlRpcValue list;
  std::vector<std::optional<double>> out;
  if (!nh_.getParam(key, list) || list.getType() != XmlRpc::XmlRpcValue::TypeArray) return out;
  for (int i = 0; i < list.size(); ++i) out.push_back(xmlNumber(list[i]));
  return out;
}

std::vector<std::pair<std::string, std::optional<double>>> RosParamSource::numberMap(
    const std::string& key) const {
  XmlRpc::XmlRpcValue map;
  std::vector<std::pair<std::string, std::optional<double>>> out;
  if (!nh_.getParam(key, map) || map.getType() != XmlRpc::XmlRpcValue::TypeStruct) return out;
  for (auto& entry : map) out.emplace_back(entry.first, xmlNumber(entry.second));
  return out;
}

std::unique_ptr<ParamSource> RosParamSource::child(const std::string& ns) const {
  return std::make_unique<RosParamSource>(ros::NodeHandle(nh_, ns));
}

YAML::Node YamlParamSource::lookup(const YAML::Node& map, const std::string& path) {
  YAML::Node node = map;
  for (const std::string& part : splitPath(path)) {
    node.reset(member(node, part));  // rebinds (operator= would write into the document)
    if (!node.IsDefined()) break;
  }
  return node;
}

std::vector<std::string> YamlParamSource::keys(const YAML::Node& map) {
  std::vector<std::string> out;
  if (!map.IsMap()) return out;
  const auto add = [&out](const std::string& k) {
    if (k != "<<" && std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
  };
  for (const auto& entry : map) add(entry.first.Scalar());
  for (const auto& entry : map) {
    if (entry.first.Scalar() != "<<") continue;
    if (entry.second.IsMap()) {
      for (const auto& k : keys(entry.second)) add(k);
    } else if (entry.second.IsSequence()) {
      for (const auto& merged : entry.second) {
        for (const auto& k : keys(merged)) add(k);
      }
    }
  }
  return out;
}

void YamlParamSource::set(YAML::Node map, const std::string& path, const YAML::Node& value) {
  const std::vector<std::string> parts = splitPath(path);
  if (parts.empty()) throw std::runtime_error("empty parameter name");
  YAML::Node node = map;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!node.IsMap()) throw std::runtime_error("cannot set " + path + ": not a map");
    bool owned = false;
    for (const auto& entry : node) owned = owned || entry.first.Scalar() == parts[i];
    if (!owned) {
      const YAML::Node merged = member(node, parts[i]);
      node[parts[i]] = merged.IsMap() ? YAML::Clone(merged) : YAML::Node(YAML::NodeType::Map);
    }
    node.reset(node[parts[i]]);  // rebinds to the child
  }
  if (!node.IsMap()) throw std::runtime_error("cannot set " + path + ": not a map");
  node[parts.back()] = value;
}

ParamSource::Shape YamlParamSource::shape(const std::string& key) const {
  const YAML::Node v = lookup(block_, key);
  if (!v.IsDefined() || v.IsNull()) return Shape::kMissing;
  if (v.IsSequence()) return Shape::kList;
  if (v.IsMap()) return Shape::kMap;
  return Shape::kScalar;
}

bool YamlParamSource::get(const std::string& key, std::string* value) const {
  const YAML::Node v = lookup(block_, key);
  // rosparam loads an unquoted number or boolean as that type, which is not a string.
  if (!v.IsDefined() || !v.IsScalar()) return false;
  if (v.Tag() != "!" && (yamlNumber(v) || yamlBool(v))) return false;
  *value = v.Scalar();
  return true;
}

bool YamlParamSource::get(const std::string& key, double* value) const {
  const auto d = yamlNumber(lookup(block_, key));
  if (!d) return false;
  *value = *d;
  return true;
}

bool YamlParamSource::get(const std::string& key, bool* value) const {
  const auto b = yamlBool(lookup(block_, key));
  if (!b) return false;
  *value = *b;
  return true;
}

std::vector<std::optional<double>> YamlParamSource::numberList(const std::string& key) const {
  const YAML::Node list = lookup(block_, key);
  std::vector<std::optional<double>> out;
  if (!list.IsDefined() || !list.IsSequence()) return out;
  for (const auto& v : list) out.push_back(yamlNumber(v));
  return out;
}

std::vector<std::pair<std::string, std::optional<double>>> YamlParamSource::numberMap(
    const std::string& key) const {
  const YAML::Node map = lookup(block_, key);
  std::vector<std::pair<std::string, std::optional<double>>> out;
  for (const std::string& k : keys(map)) out.emplace_back(k, yamlNumber(member(map, k)));
  return out;
}

std::unique_ptr<ParamSource> YamlParamSource::child(const std::string& ns) const {
  return std::make_unique<YamlParamSource>(lookup(block_, ns), name_ + "/" + ns);
}

}  // namespace fusion_nodes
