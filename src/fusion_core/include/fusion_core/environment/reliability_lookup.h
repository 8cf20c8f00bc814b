// A sensor model's reliability (the CPT of thesis 4.18/4.21, P(+|occ) and P(+|free)) tabulated
// over (distance, off-axis angle) once per sensor, so that assimilating a reading costs one table
// look-up per cell instead of a model evaluation. Entries are quantised to one byte each, the form
// the local maps store per cell ("reliability at its last observation", 2 bytes per cell).
// Any model works: pass a callable, e.g. [&](double r, double a) { return model.reliability(r, a);
// } with issue 6a's SensorModel.
#pragma once

#include "fusion_core/environment/cell_belief.h"
#include "fusion_core/environment/grid_geometry.h"
#include "fusion_core/environment/sensor_model.h"

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

namespace fusion_core::environment {

// A Reliability in two bytes: value = byte / 255.
struct QuantizedReliability {
  std::uint8_t hit = 128;
  std::uint8_t false_alarm = 128;

  static std::uint8_t quantize(float p) {
    const float clamped = p < 0.0f ? 0.0f : (p > 1.0f ? 1.0f : p);
    return static_cast<std::uint8_t>(std::lround(clamped * 255.0f));
  }
  static QuantizedReliability from(const Reliability& r) {
    return {quantize(r.hit), quantize(r.false_alarm)};
  }
  Reliability value() const { return {hit / 255.0f, false_alarm / 255.0f}; }
  friend bool operator==(QuantizedReliability a, QuantizedReliability b) {
    return a.hit == b.hit && a.false_alarm == b.false_alarm;
  }
};

class ReliabilityLookup {
 public:
  using Model = std::function<Reliability(double range, double off_axis_angle)>;

  // The same reliability everywhere. Default: identity CPT (hit 1, false alarm 0), i.e. the
  // sensor's likelihoods reach the cell unweighted, as in Elfes' grid (thesis 4.4.1).
  explicit ReliabilityLookup(Reliability constant = Reliability{1.0f, 0.0f});

  // Samples model at bin centres over [0, max_range] x [0, max_angle] (|angle|: models are
  // symmetric about the axis). Look-ups beyond the table clamp to its edge: evidence builders
  // call extendTo() first for a reading that reaches past it. Throws std::invalid_argument for
  // non-positive/non-finite extents or steps, more than kMaxBins bins, or a model value outside
  // [0, 1]. Defaults: 1 cm range bins, 0.5 degree angle bins. The model is kept (for extendTo).
  ReliabilityLookup(Model model, double max_range, double max_angle, double range_step = 0.01,
                    double angle_step = 0.5 * M_PI / 180.0);

  // The SensorModel's reliability() over the same extents; the lookup shares the model.
  static ReliabilityLookup fromModel(std::shared_ptr<const SensorModel> model, double max_range,
                                     double max_angle, double range_step = 0.01,
                                     double angle_step = 0.5 * M_PI / 180.0) {
    if (!model) throw std::invalid_argument("ReliabilityLookup: no sensor model");
    return ReliabilityLookup(
        [model = std::move(model)](double r, double a) { return model->reliability(r, a); },
        max_range, max_angle, range_step, angle_step);
  }
  // The same with a model the caller keeps alive as long as the lookup.
  static ReliabilityLookup fromModel(const SensorModel& model, double max_range, double max_angle,
                                     double range_step = 0.01,
                                     double angle_step = 0.5 * M_PI / 180.0) {
    return ReliabilityLookup([&model](double r, double a) { return model.reliability(r, a); },
                             max_range, max_angle, range_step, angle_step);
  }

  static constexpr double kMaxBins = 1.0e7;

  // Whether look-ups up to `range` (m) and |off-axis angle| `angle` (rad) fall inside the table
  // (a constant lookup covers everything). A micro-unit over is inside: a sensor_msgs/Range's
  // float32 field of view rounds 25 degrees up past the double extent.
  bool covers(double range, double angle) const {
    constexpr double kSlack = 1e-6;
    return !model_ || (range <= max_range_ + kSlack && std::fabs(angle) <= max_angle_ + kSlack);
  }
  // Rebuilds the table from its model over at least [0, range] x [0, |angle|] (angles up to pi),
  // each extent growing by at least a quarter so that a slowly growing input rebuilds it a few
  // times only. True if the table now covers them; false, the table unchanged, if it has no
  // model or would exceed kMaxBins (non-finite extents included).
  bool extendTo(double range, double angle);
  double maxRange() const { return max_range_; }  // m (infinite for a constant lookup)
  double maxAngle() const { return max_angle_; }  // rad

  FUSION_CORE_HOT QuantizedReliability at(float range, float off_axis_angle) const {
    int r = static_cast<int>(range * inverse_range_step_);
    int a = static_cast<int>(std::fabs(off_axis_angle) * inverse_angle_step_);
    r = r < 0 ? 0 : (r >= range_bins_ ? range_bins_ - 1 : r);
    a = a >= angle_bins_ ? angle_bins_ - 1 : a;
    return entries_[static_cast<std::size_t>(r) * angle_bins_ + a];
  }

  int rangeBins() const { return range_bins_; }
  int angleBins() const { return angle_bins_; }

 private:
  void build(double max_range, double max_angle);

  Model model_;  // empty for a constant lookup
  double max_range_ = INFINITY, max_angle_ = M_PI;
  double range_step_ = 0.0, angle_step_ = 0.0;
  int range_bins_ = 1;
  int angle_bins_ = 1;
  float inverse_range_step_ = 0.0f;
  float inverse_angle_step_ = 0.0f;
  std::vector<QuantizedReliability> entries_;
};

}  // namespace fusion_core::environment
