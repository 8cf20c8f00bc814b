#pragma once
// Compass deviation as a function of the sensor heading: the residual of a swing
// calibration (the robot turned through known headings), east positive, interpolated
// linearly and periodically over 360 degrees. magnetic = sensor + deviation(sensor).

#include <string>
#include <utility>
#include <vector>

namespace robot_driver {
namespace config {
class YamlReader;
}
namespace compass {

class DeviationTable {
 public:
  DeviationTable() = default;  // no deviation
  // points: (sensor heading deg in [0, 360), deviation deg), any order. Throws
  // std::invalid_argument for duplicate or out-of-range headings, |deviation| > 45 deg, or
  // a table whose corrected heading is not monotonic (a table that folds cannot be inverted).
  explicit DeviationTable(std::vector<std::pair<double, double>> points);

  double deviation(double sensor_deg) const;
  double magneticFromSensor(double sensor_deg) const;
  // Inverse, for true-heading sentences (HDT) where the sensor heading must be inferred.
  double sensorFromMagnetic(double magnetic_deg) const;
  bool empty() const { return points_.empty(); }
  const std::vector<std::pair<double, double>>& points() const { return points_; }

 private:
  std::vector<std::pair<double, double>> points_;  // sorted by heading
};

// The table under `key` (compass.yaml's deviation_table; absent or null: no deviation), a
// list of [sensor_heading_deg, deviation_deg]. Throws std::runtime_error naming the key.
DeviationTable readDeviationTable(const config::YamlReader& reader, const std::string& key);

// Wraps degrees into [0, 360).
double wrap360(double deg);

}  // namespace compass
}  // namespace robot_driver
