// Sensor models of the environment fusion (thesis 4.4.3, 4.5.2, Fig 4-12): the model is split in
// (i) the likelihood vector a reading yields (the sensor's estimate, lambda_ext) and (ii) the
// reliability of that reading, the CPT P(reading | cell state) held by the fusion network, which
// depends on the range and off-axis angle of the cell from the sensor (the distance node of Fig
// 4-10 is deterministic and folded into the model, as the thesis does for Fig 4-11).
#pragma once

#include "fusion_core/environment/cell_belief.h"

#include <vector>

namespace fusion_core::environment {

// A field of view covering every direction (2 pi rad).
constexpr double kFullCircle = 6.283185307179586;

class SensorModel {
 public:
  // Throws std::invalid_argument unless both readings are usable (finite, positive components) and
  // the positive reading favours occupied, the negative one free.
  SensorModel(Likelihood positive_reading, Likelihood negative_reading);
  virtual ~SensorModel() = default;

  // CPT of a cell at `range_m` from the sensor and `off_axis_rad` from its axis (sign ignored):
  // hit = P(+|occupied), false_alarm = P(+|free). NaN or negative range, NaN angle, or a cell
  // outside the field of view give kUninformative (documented no-op, no exception: hot path).
  virtual Reliability reliability(double range_m, double off_axis_rad) const = 0;

  // Whether a cell at that angle lies in the sensor's field of view.
  virtual bool inFieldOfView(double off_axis_rad) const = 0;

  // lambda_ext of a reading asserting an object (e.g. (0.7, 0.2)) / asserting none (e.g. (0.2,
  // 0.7)) in the cell.
  const Likelihood& positiveReading() const { return positive_; }
  const Likelihood& negativeReading() const { return negative_; }
  const Likelihood& reading(bool object_detected) const {
    return object_detected ? positive_ : negative_;
  }

 private:
  Likelihood positive_;
  Likelihood negative_;
};

// Fig 4-12-like parametric reliability: the gap of hit and false alarm to 0.5 shrinks with range
// as g(r) = 1/(1 + (r/half_range)^exponent) and with the off-axis angle as a(theta) =
// exp(-theta^2/(2 angular_sigma^2)):
//   hit(r, theta) = 0.5 + (hit_near - 0.5) g(r) a(theta)
//   false_alarm(r, theta) = 0.5 - (0.5 - false_alarm_near) g(r) a(theta)
// so hit > false_alarm at every finite range and both tend to 0.5 with distance.
struct DecayingReliability {
  double hit_near = 0.95;          // P(+|occ) on axis at range 0
  double false_alarm_near = 0.08;  // P(+|free) on axis at range 0
  double half_range = 3.0;         // m, range at which the gap to 0.5 halves
  double exponent = 2.0;           // steepness of the decay with range
  double angular_sigma = 0.2182;   // rad, angle at which the gap falls to e^-1/2 of the axis value
  double field_of_view = kFullCircle;  // rad, full aperture; outside: uninformative

  // Throws std::invalid_argument with the offending parameter named.
  void validate() const;
  Reliability at(double range_m, double off_axis_rad) const;
};

// Defaults of the concrete models (also the defaults of config/environment_models.yaml). They share
// the ratio (hit_near-0.5)/(0.5-false_alarm_near) = 15/14 so that the sonar/vision crossover is the
// same range (4.99 m) for hit and false alarm.
DecayingReliability defaultSonarReliability();   // 0.95/0.08, half 3 m, sigma 12.5 deg (half cone)
DecayingReliability defaultVisionReliability();  // 0.80/0.22, half 4.06 m, sigma 30 deg, FOV 45 deg

class DecayingSensorModel : public SensorModel {
 public:
  DecayingSensorModel(const DecayingReliability& parameters, Likelihood positive_reading,
                      Likelihood negative_reading);
  Reliability reliability(double range_m, double off_axis_rad) const override;
  bool inFieldOfView(double off_axis_rad) const override;
  const DecayingReliability& parameters() const { return parameters_; }

 private:
  DecayingReliability parameters_;
};

// Ultrasonic sensor: very reliable at short range, poor beyond a few metres.
class SonarModel : public DecayingSensorModel {
 public:
  explicit SonarModel(const DecayingReliability& parameters = defaultSonarReliability(),
                      Likelihood positive_reading = {0.7, 0.2},
                      Likelihood negative_reading = {0.2, 0.7});
};

// Stereo vision: less reliable close by, better than sonar beyond ~5 m; 45 deg field of view per
// camera by default.
class VisionModel : public DecayingSensorModel {
 public:
  explicit VisionModel(const DecayingReliability& parameters = defaultVisionReliability(),
                       Likelihood positive_reading = {0.7, 0.2},
                       Likelihood negative_reading = {0.2, 0.7});
};

// A user-defined model: tables hit[i][j], false_alarm[i][j] over ranges[i] (m) and off-axis angles
// angles[j] (rad, magnitudes), bilinearly interpolated and held constant beyond the axes' ends.
struct ReliabilityTable {
  std::vector<double> ranges;                    // strictly increasing, >= 0
  std::vector<double> angles;                    // strictly increasing, >= 0
  std::vector<std::vector<double>> hit;          // [range][angle], in [0, 1]
  std::vector<std::vector<double>> false_alarm;  // [range][angle], in [0, 1], < hit
  double field_of_view = kFullCircle;            // rad, full aperture; outside: uninformative
};

class TabulatedSensorModel : public SensorModel {
 public:
  // Throws std::invalid_argument naming the first violation: empty or non-monotone axis, table
  // shape not ranges x angles, probability outside [0, 1] or NaN, hit <= false_alarm.
  TabulatedSensorModel(ReliabilityTable table, Likelihood positive_reading,
                       Likelihood negative_reading);
  Reliability reliability(double range_m, double off_axis_rad) const override;
  bool inFieldOfView(double off_axis_rad) const override;
  const ReliabilityTable& table() const { return table_; }

 private:
  ReliabilityTable table_;
};

}  // namespace fusion_core::environment
