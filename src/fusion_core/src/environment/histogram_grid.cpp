#include "fusion_core/environment/histogram_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fusion_core::environment {

int histogramUpdate(int count, bool detected, const HistogramGridParameters& p) {
  const int next = detected ? count + p.increment : count - p.decrement;
  return std::clamp(next, 0, p.max_count);
}

int HistogramGridConfiguration::count(double log_ratio) const {
  return static_cast<int>(std::lround((log_ratio + bound) / step));
}

HistogramGridConfiguration histogramGridConfiguration(const HistogramGridParameters& p,
                                                      double step) {
  if (!(step > 0.0) || !std::isfinite(step))
    throw std::invalid_argument("histogram grid: step must be finite and > 0, got " +
                                std::to_string(step));
  if (p.increment <= 0 || p.decrement <= 0 || p.max_count <= 0)
    throw std::invalid_argument("histogram grid: increment, decrement and max_count must be > 0");
  if (p.threshold < 1 || p.threshold > p.max_count)
    throw std::invalid_argument("histogram grid: threshold must be in [1, max_count], got " +
                                std::to_string(p.threshold));
  HistogramGridConfiguration c;
  c.step = step;
  c.bound = 0.5 * p.max_count * step;
  c.initial_log_ratio = -c.bound;
  c.detected = {std::exp(p.increment * step), 1.0};
  c.crossed = {1.0, std::exp(p.decrement * step)};
  // Midway between the log ratios of counts threshold-1 and threshold; belief = sigmoid(l).
  const double l = (p.threshold - 0.5) * step - c.bound;
  c.occupied_belief = 1.0 / (1.0 + std::exp(-l));
  return c;
}

}  // namespace fusion_core::environment
