#include "robot_driver/compass/deviation_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "robot_driver/config/yaml_reader.h"

namespace robot_driver {
namespace compass {

double wrap360(double deg) {
  double w = std::fmod(deg, 360.0);
  if (w < 0.0) w += 360.0;
  return w >= 360.0 ? 0.0 : w;
}

DeviationTable::DeviationTable(std::vector<std::pair<double, double>> points)
    : points_(std::move(points)) {
  std::sort(points_.begin(), points_.end());
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const auto& [heading, deviation] = points_[i];
    if (!(heading >= 0.0 && heading < 360.0)) {
      throw std::invalid_argument("deviation table heading " + std::to_string(heading) +
                                  " deg is outside [0, 360)");
    }
    if (!(std::fabs(deviation) <= 45.0)) {
      throw std::invalid_argument("deviation of " + std::to_string(deviation) + " deg at " +
                                  std::to_string(heading) + " deg is not plausible (> 45 deg)");
    }
    if (i > 0 && heading == points_[i - 1].first) {
      throw std::invalid_argument("deviation table lists heading " + std::to_string(heading) +
                                  " deg twice");
    }
  }
  // The corrected heading must grow with the sensor heading between every pair of points
  // (including the wrap from the last to the first), or the inverse is ambiguous.
  for (std::size_t i = 0; points_.size() > 1 && i < points_.size(); ++i) {
    const auto& a = points_[i];
    const auto& b = points_[(i + 1) % points_.size()];
    const double span = i + 1 < points_.size() ? b.first - a.first : b.first + 360.0 - a.first;
    if (span + (b.second - a.second) <= 0.0) {
      throw std::invalid_argument("deviation table folds between " + std::to_string(a.first) +
                                  " and " + std::to_string(b.first) + " deg");
    }
  }
}

double DeviationTable::deviation(double sensor_deg) const {
  if (points_.empty()) return 0.0;
  if (points_.size() == 1) return points_.front().second;
  const double h = wrap360(sensor_deg);
  // First point with heading > h; interpolate between it and its predecessor, periodically.
  const auto upper = std::upper_bound(points_.begin(), points_.end(), h,
                                      [](double v, const auto& p) { return v < p.first; });
  const auto& b = upper == points_.end() ? points_.front() : *upper;
  const auto& a = upper == points_.begin() ? points_.back() : *(upper - 1);
  double span = b.first - a.first;
  double offset = h - a.first;
  if (span <= 0.0) span += 360.0;
  if (offset < 0.0) offset += 360.0;
  return a.second + (b.second - a.second) * offset / span;
}

double DeviationTable::magneticFromSensor(double sensor_deg) const {
  return wrap360(sensor_deg + deviation(sensor_deg));
}

double DeviationTable::sensorFromMagnetic(double magnetic_deg) const {
  const double m = wrap360(magnetic_deg);
  if (points_.size() < 2) return wrap360(m - deviation(m));
  // magnetic(sensor) is piecewise linear and increasing: find the segment holding m.
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const auto& a = points_[i];
    const auto& b = points_[(i + 1) % points_.size()];
    const double span = i + 1 < points_.size() ? b.first - a.first : b.first + 360.0 - a.first;
    const double m_a = a.first + a.second;
    const double rise = span + b.second - a.second;
    const double along = wrap360(m - m_a);
    if (along < rise) return wrap360(a.first + along / rise * span);
  }
  return wrap360(m - deviation(m));  // unreachable for a valid table
}

DeviationTable readDeviationTable(const config::YamlReader& reader, const std::string& key) {
  std::vector<std::pair<double, double>> points;
  const auto rows = reader.sequence(key);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const YAML::Node& row = rows[i].node();
    try {
      if (!row.IsSequence() || row.size() != 2) throw YAML::Exception(YAML::Mark(), "");
      points.emplace_back(row[0].as<double>(), row[1].as<double>());
    } catch (const YAML::Exception&) {
      reader.fail(key,
                  "entry " + std::to_string(i) + " must be [sensor_heading_deg, deviation_deg]");
    }
  }
  try {
    return DeviationTable(points);
  } catch (const std::invalid_argument& e) {
    reader.fail(key, e.what());
  }
}

}  // namespace compass
}  // namespace robot_driver
