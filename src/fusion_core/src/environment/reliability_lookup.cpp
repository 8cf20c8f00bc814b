#include "fusion_core/environment/reliability_lookup.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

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

double binsFor(double max_range, double max_angle, double range_step, double angle_step) {
  return (std::ceil(max_range / range_step) + 1.0) * (std::ceil(max_angle / angle_step) + 1.0);
}
}  // namespace

ReliabilityLookup::ReliabilityLookup(Reliability constant) {
  checkProbability(constant.hit, "hit", 0.0, 0.0);
  checkProbability(constant.false_alarm, "false_alarm", 0.0, 0.0);
  entries_.assign(1, QuantizedReliability::from(constant));
}

ReliabilityLookup::ReliabilityLookup(Model model, double max_range, double max_angle,
                                     double range_step, double angle_step)
    : model_(std::move(model)),
      max_range_(max_range),
      max_angle_(max_angle),
      range_step_(range_step),
      angle_step_(angle_step) {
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
  if (!model_) throw std::invalid_argument("ReliabilityLookup: no sensor model");
  if (binsFor(max_range, max_angle, range_step, angle_step) > kMaxBins) {
    throw std::invalid_argument("ReliabilityLookup: more than 1e7 bins; use coarser steps");
  }
  build(max_range, max_angle);
}

bool ReliabilityLookup::extendTo(double range, double angle) {
  if (covers(range, angle)) return true;
  if (!model_ || !std::isfinite(range) || !std::isfinite(angle)) return false;
  const double new_range = range > max_range_ ? std::max(range, 1.25 * max_range_) : max_range_;
  const double wanted_angle = std::min(std::fabs(angle), M_PI);
  const double new_angle = wanted_angle > max_angle_
                               ? std::min(M_PI, std::max(wanted_angle, 1.25 * max_angle_))
                               : max_angle_;
  if (binsFor(new_range, new_angle, range_step_, angle_step_) > kMaxBins) return false;
  try {
    build(new_range, new_angle);
  } catch (const std::invalid_argument&) {
    return false;  // the model is invalid out there: the table stays as it was
  }
  return covers(range, wanted_angle);
}

void ReliabilityLookup::build(double max_range, double max_angle) {
  const int range_bins = static_cast<int>(std::ceil(max_range / range_step_)) + 1;
  const int angle_bins = static_cast<int>(std::ceil(max_angle / angle_step_)) + 1;
  std::vector<QuantizedReliability> entries(static_cast<std::size_t>(range_bins) * angle_bins);
  for (int r = 0; r < range_bins; ++r) {
    const double range = (r + 0.5) * range_step_;
    for (int a = 0; a < angle_bins; ++a) {
      const double angle = (a + 0.5) * angle_step_;
      const Reliability value = model_(range, angle);
      checkProbability(value.hit, "hit", range, angle);
      checkProbability(value.false_alarm, "false_alarm", range, angle);
      entries[static_cast<std::size_t>(r) * angle_bins + a] = QuantizedReliability::from(value);
    }
  }
  entries_ = std::move(entries);
  range_bins_ = range_bins;
  angle_bins_ = angle_bins;
  inverse_range_step_ = static_cast<float>(1.0 / range_step_);
  inverse_angle_step_ = static_cast<float>(1.0 / angle_step_);
  max_range_ = max_range;
  max_angle_ = max_angle;
}

}  // namespace fusion_core::environment
