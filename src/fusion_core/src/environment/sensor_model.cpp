#include "fusion_core/environment/sensor_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fusion_core::environment {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

void requireRange(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

std::string str(double v) { return std::to_string(v); }

bool insideFieldOfView(double field_of_view, double off_axis_rad) {
  return std::abs(off_axis_rad) <= 0.5 * field_of_view;
}

// Index i and weight t so that x ~ axis[i] (1-t) + axis[i+1] t, clamped to the axis ends.
void bracket(const std::vector<double>& axis, double x, std::size_t& i, double& t) {
  if (axis.size() == 1 || x <= axis.front()) {
    i = 0;
    t = 0.0;
    return;
  }
  if (x >= axis.back()) {
    i = axis.size() - 2;
    t = 1.0;
    return;
  }
  i = static_cast<std::size_t>(std::upper_bound(axis.begin(), axis.end(), x) - axis.begin()) - 1;
  t = (x - axis[i]) / (axis[i + 1] - axis[i]);
}

double interpolate(const std::vector<std::vector<double>>& v, std::size_t i, double ti,
                   std::size_t j, double tj) {
  const std::size_t i1 = std::min(i + 1, v.size() - 1);
  const std::size_t j1 = std::min(j + 1, v[0].size() - 1);
  const double low = v[i][j] * (1.0 - tj) + v[i][j1] * tj;
  const double high = v[i1][j] * (1.0 - tj) + v[i1][j1] * tj;
  return low * (1.0 - ti) + high * ti;
}

void validateAxis(const std::vector<double>& axis, const std::string& name) {
  requireRange(!axis.empty(), "sensor model table: " + name + " axis is empty");
  for (std::size_t i = 0; i < axis.size(); ++i) {
    requireRange(std::isfinite(axis[i]) && axis[i] >= 0.0,
                 "sensor model table: " + name + "[" + std::to_string(i) +
                     "] must be finite and >= 0, got " + str(axis[i]));
    if (i > 0) {
      requireRange(axis[i] > axis[i - 1], "sensor model table: " + name +
                                              " must be strictly increasing (entry " +
                                              std::to_string(i) + ")");
    }
  }
}

void validateFieldOfView(double fov) {
  requireRange(
      fov > 0.0 && fov <= kFullCircle + 1e-9,
      "sensor model: field_of_view must be in (0, 360] deg, got " + str(fov / kDegree) + " deg");
}

}  // namespace

SensorModel::SensorModel(Likelihood positive_reading, Likelihood negative_reading)
    : positive_(positive_reading), negative_(negative_reading) {
  requireRange(isUsable(positive_),
               "sensor model: positive_reading needs finite positive components, got (" +
                   str(positive_.occupied) + ", " + str(positive_.free) + ")");
  requireRange(isUsable(negative_),
               "sensor model: negative_reading needs finite positive components, got (" +
                   str(negative_.occupied) + ", " + str(negative_.free) + ")");
  requireRange(positive_.occupied > positive_.free,
               "sensor model: positive_reading must favour occupied (occupied > free)");
  requireRange(negative_.occupied < negative_.free,
               "sensor model: negative_reading must favour free (occupied < free)");
}

void DecayingReliability::validate() const {
  requireRange(hit_near > 0.5 && hit_near <= 1.0,
               "sensor model: hit_near must be in (0.5, 1], got " + str(hit_near));
  requireRange(false_alarm_near >= 0.0 && false_alarm_near < 0.5,
               "sensor model: false_alarm_near must be in [0, 0.5), got " + str(false_alarm_near));
  requireRange(half_range > 0.0 && std::isfinite(half_range),
               "sensor model: half_range must be finite and > 0, got " + str(half_range));
  requireRange(exponent > 0.0 && std::isfinite(exponent),
               "sensor model: exponent must be finite and > 0, got " + str(exponent));
  requireRange(angular_sigma > 0.0 && std::isfinite(angular_sigma),
               "sensor model: angular_sigma must be finite and > 0, got " + str(angular_sigma));
  validateFieldOfView(field_of_view);
}

Reliability DecayingReliability::at(double range_m, double off_axis_rad) const {
  if (!(range_m >= 0.0) || std::isnan(off_axis_rad) ||
      !insideFieldOfView(field_of_view, off_axis_rad))
    return kUninformative;
  const double x = range_m / half_range;
  const double g = 1.0 / (1.0 + (exponent == 2.0 ? x * x : std::pow(x, exponent)));
  const double a = std::exp(-0.5 * off_axis_rad * off_axis_rad / (angular_sigma * angular_sigma));
  const double w = g * a;
  return {static_cast<float>(0.5 + (hit_near - 0.5) * w),
          static_cast<float>(0.5 - (0.5 - false_alarm_near) * w)};
}

DecayingReliability defaultSonarReliability() {
  DecayingReliability r;
  r.hit_near = 0.95;
  r.false_alarm_near = 0.08;
  r.half_range = 3.0;
  r.exponent = 2.0;
  r.angular_sigma = 12.5 * kDegree;
  r.field_of_view = 2.0 * kPi;
  return r;
}

DecayingReliability defaultVisionReliability() {
  DecayingReliability r;
  r.hit_near = 0.80;
  r.false_alarm_near = 0.22;
  r.half_range = 4.06;
  r.exponent = 2.0;
  r.angular_sigma = 30.0 * kDegree;
  r.field_of_view = 45.0 * kDegree;
  return r;
}

DecayingSensorModel::DecayingSensorModel(const DecayingReliability& parameters,
                                         Likelihood positive_reading, Likelihood negative_reading)
    : SensorModel(positive_reading, negative_reading), parameters_(parameters) {
  parameters_.validate();
}

Reliability DecayingSensorModel::reliability(double range_m, double off_axis_rad) const {
  return parameters_.at(range_m, off_axis_rad);
}

bool DecayingSensorModel::inFieldOfView(double off_axis_rad) const {
  return insideFieldOfView(parameters_.field_of_view, off_axis_rad);
}

SonarModel::SonarModel(const DecayingReliability& parameters, Likelihood positive_reading,
                       Likelihood negative_reading)
    : DecayingSensorModel(parameters, positive_reading, negative_reading) {}

VisionModel::VisionModel(const DecayingReliability& parameters, Likelihood positive_reading,
                         Likelihood negative_reading)
    : DecayingSensorModel(parameters, positive_reading, negative_reading) {}

TabulatedSensorModel::TabulatedSensorModel(ReliabilityTable table, Likelihood positive_reading,
                                           Likelihood negative_reading)
    : SensorModel(positive_reading, negative_reading), table_(std::move(table)) {
  validateAxis(table_.ranges, "ranges");
  validateAxis(table_.angles, "angles");
  validateFieldOfView(table_.field_of_view);
  const auto check_shape = [&](const std::vector<std::vector<double>>& v, const std::string& name) {
    requireRange(v.size() == table_.ranges.size(), "sensor model table: " + name + " has " +
                                                       std::to_string(v.size()) +
                                                       " rows, expected one per range (" +
                                                       std::to_string(table_.ranges.size()) + ")");
    for (std::size_t i = 0; i < v.size(); ++i) {
      requireRange(v[i].size() == table_.angles.size(),
                   "sensor model table: " + name + "[" + std::to_string(i) + "] has " +
                       std::to_string(v[i].size()) + " entries, expected one per angle (" +
                       std::to_string(table_.angles.size()) + ")");
      for (std::size_t j = 0; j < v[i].size(); ++j) {
        requireRange(v[i][j] >= 0.0 && v[i][j] <= 1.0,
                     "sensor model table: " + name + "[" + std::to_string(i) + "][" +
                         std::to_string(j) + "] must be a probability in [0, 1], got " +
                         str(v[i][j]));
      }
    }
  };
  check_shape(table_.hit, "hit");
  check_shape(table_.false_alarm, "false_alarm");
  for (std::size_t i = 0; i < table_.ranges.size(); ++i) {
    for (std::size_t j = 0; j < table_.angles.size(); ++j) {
      requireRange(table_.hit[i][j] > table_.false_alarm[i][j],
                   "sensor model table: hit[" + std::to_string(i) + "][" + std::to_string(j) +
                       "] = " + str(table_.hit[i][j]) + " must exceed false_alarm = " +
                       str(table_.false_alarm[i][j]) + " (thesis: P(+|occ) > P(+|free))");
    }
  }
}

Reliability TabulatedSensorModel::reliability(double range_m, double off_axis_rad) const {
  if (!(range_m >= 0.0) || std::isnan(off_axis_rad) || !inFieldOfView(off_axis_rad))
    return kUninformative;
  std::size_t i = 0, j = 0;
  double ti = 0.0, tj = 0.0;
  bracket(table_.ranges, range_m, i, ti);
  bracket(table_.angles, std::abs(off_axis_rad), j, tj);
  return {static_cast<float>(interpolate(table_.hit, i, ti, j, tj)),
          static_cast<float>(interpolate(table_.false_alarm, i, ti, j, tj))};
}

bool TabulatedSensorModel::inFieldOfView(double off_axis_rad) const {
  return insideFieldOfView(table_.field_of_view, off_axis_rad);
}

}  // namespace fusion_core::environment
