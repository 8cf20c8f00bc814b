#include "robot_driver/config/yaml_reader.h"

#include <algorithm>
#include <sstream>

namespace robot_driver {
namespace config {

YamlReader::YamlReader(YAML::Node node, std::string file, std::string path, char separator)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      separator_(separator) {}

YamlReader& YamlReader::operator=(const YamlReader& other) {
  node_.reset(other.node_);
  file_ = other.file_;
  path_ = other.path_;
  separator_ = other.separator_;
  return *this;
}

YamlReader YamlReader::loadFile(const std::string& path) {
  try {
    return YamlReader(YAML::LoadFile(path), path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

YamlReader YamlReader::parse(const std::string& text, const std::string& what) {
  try {
    return YamlReader(YAML::Load(text));
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(what + " is not valid YAML: " + e.what());
  }
}

std::vector<std::string> YamlReader::unknownKeys(const std::vector<std::string>& known) const {
  std::vector<std::string> unknown;
  if (!node_.IsMap()) return unknown;
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(known.begin(), known.end(), key) == known.end()) unknown.push_back(key);
  }
  return unknown;
}

void YamlReader::expectKeys(const std::vector<std::string>& known) const {
  if (!node_.IsMap() && !node_.IsNull()) throw error("must be a map of keys");
  const auto unknown = unknownKeys(known);
  if (unknown.empty()) return;
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  fail(unknown.front(), "is not a known key (known: " + list + ")");
}

YamlReader YamlReader::child(const std::string& key) const {
  if (!has(key)) fail(key, "is missing");
  return YamlReader(node_[key], file_, join(key), separator_);
}

YamlReader YamlReader::childOrEmpty(const std::string& key) const {
  if (!has(key) || node_[key].IsNull()) {
    return YamlReader(YAML::Node(YAML::NodeType::Map), file_, join(key), separator_);
  }
  return YamlReader(node_[key], file_, join(key), separator_);
}

std::vector<YamlReader> YamlReader::sequence(const std::string& key) const {
  std::vector<YamlReader> items;
  if (!has(key) || node_[key].IsNull()) return items;
  const YamlReader list = child(key);
  if (!list.isSequence()) fail(key, "must be a list");
  for (std::size_t i = 0; i < list.size(); ++i) items.push_back(list.at(i));
  return items;
}

std::vector<YamlReader> YamlReader::sequence(const std::string& key, std::size_t expected) const {
  if (!has(key) || !node_[key].IsSequence() || node_[key].size() != expected) {
    fail(key, "must list exactly " + std::to_string(expected) + " entries");
  }
  return sequence(key);
}

YamlReader YamlReader::at(std::size_t i) const {
  return YamlReader(node_[i], file_, path_ + "[" + std::to_string(i) + "]", separator_);
}

double YamlReader::checked(const std::string& key, double value, double low, double high) const {
  if (!std::isfinite(value)) fail(key, "must be a finite number");
  if (value < low || value > high) {
    std::ostringstream s;
    s << "= " << value << " is outside [" << low << ", " << high << "]";
    fail(key, s.str());
  }
  return value;
}

double YamlReader::number(const std::string& key, double low, double high) const {
  return checked(key, get<double>(key), low, high);
}

double YamlReader::number(const std::string& key, double fallback, double low, double high) const {
  return checked(key, get<double>(key, fallback), low, high);
}

double YamlReader::positive(const std::string& key) const {
  const double v = get<double>(key);
  if (!(v > 0.0) || !std::isfinite(v)) fail(key, "must be a positive number");
  return v;
}

double YamlReader::positive(const std::string& key, double fallback) const {
  return has(key) ? positive(key) : fallback;
}

double YamlReader::nonNegative(const std::string& key, double fallback) const {
  const double v = get<double>(key, fallback);
  if (!(v >= 0.0) || !std::isfinite(v)) fail(key, "must be zero or positive");
  return v;
}

double YamlReader::finite(const std::string& key) const {
  const double v = get<double>(key);
  if (!std::isfinite(v)) fail(key, "must be a finite number");
  return v;
}

std::string YamlReader::join(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return path_ + separator_ + key;
}

std::string YamlReader::name(const std::string& key) const {
  const std::string k = join(key);
  if (file_.empty()) return k;
  return k.empty() ? file_ : file_ + ": " + k;
}

void YamlReader::fail(const std::string& key, const std::string& what) const {
  throw std::runtime_error(name(key) + " " + what);
}

std::runtime_error YamlReader::error(const std::string& message) const {
  const std::string where = name("");
  return std::runtime_error(where.empty() ? message : where + ": " + message);
}

}  // namespace config
}  // namespace robot_driver
