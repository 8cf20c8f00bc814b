#include "fusion_core/environment/reliability_lookup.h"

#include <stdexcept>
#include <string>

namespace fusion_core::environment {

namespace {
void checkProbability(float p, const char* what, double range, double angle) {
  if (!(p >= 0.0f && p <= 1.0f)) {
    throw std::invalid_argument(std::string("ReliabilityLookup: sensor model ") + what + " = " +
                                std::to_string(p) + " outside [0, 1] at range " +
                                std::to_string(range) + " m, angle " + std::to_string(angle) +
                                " rad");
  }
}
}  // namespace

ReliabilityLookup::ReliabilityLookup(Reliability constant) {
  checkProbability(constant.hit, "hit", 0.0, 0.0);
  checkProbability(constant.false_alarm, "false_alarm", 0.0, 0.0);
  entries_.assign(1, QuantizedReliability::from(constant));
}

ReliabilityLookup::ReliabilityLookup(const Model& model, double max_range, double max_angle,
                                     double range_step, double angle_step) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument(std::string("ReliabilityLookup: ") + name +
                                  " must be positive and finite");
    }
  };
  positive(max_range, "max_range");
  positive(max_angle, "max_angle");
  positive(range_step, "range_step");
  positive(angle_step, "angle_step");
  if (!model) throw std::invalid_argument("ReliabilityLookup: no sensor model");
  range_bins_ = static_cast<int>(std::ceil(max_range / range_step)) + 1;
  angle_bins_ = static_cast<int>(std::ceil(max_angle / angle_step)) + 1;
  if (static_cast<double>(range_bins_) * angle_bins_ > 1.0e7) {
    throw std::invalid_argument("ReliabilityLookup: more than 1e7 bins; use coarser steps");
  }
  inverse_range_step_ = static_cast<float>(1.0 / range_step);
  inverse_angle_step_ = static_cast<float>(1.0 / angle_step);
  entries_.resize(static_cast<std::size_t>(range_bins_) * angle_bins_);
  for (int r = 0; r < range_bins_; ++r) {
    const double range = (r + 0.5) * range_step;
    for (int a = 0; a < angle_bins_; ++a) {
      const double angle = (a + 0.5) * angle_step;
      const Reliability value = model(range, angle);
      checkProbability(value.hit, "hit", range, angle);
      checkProbability(value.false_alarm, "false_alarm", range, angle);
      entries_[static_cast<std::size_t>(r) * angle_bins_ + a] = QuantizedReliability::from(value);
    }
  }
}

}  // namespace fusion_core::environment
