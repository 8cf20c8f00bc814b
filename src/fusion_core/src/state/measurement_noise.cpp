#include "fusion_core/state/measurement_noise.h"

namespace fusion_core {
namespace state {

std::string checkCovariancePolicy(const CovariancePolicy& policy, int m) {
  const auto sized = [m](const MeasurementVector& v) { return v.size() == 0 || v.size() == m; };
  if (!sized(policy.override_variance)) {
    return "covariance override has " + std::to_string(policy.override_variance.size()) +
           " values, the reading " + std::to_string(m);
  }
  if (!sized(policy.floor_variance)) {
    return "covariance floor has " + std::to_string(policy.floor_variance.size()) +
           " values, the reading " + std::to_string(m);
  }
  for (Eigen::Index i = 0; i < policy.override_variance.size(); ++i) {
    const double v = policy.override_variance(i);
    if (!std::isnan(v) && !(v > 0.0 && std::isfinite(v))) {
      return "covariance override values must be positive (or NaN to keep)";
    }
  }
  for (Eigen::Index i = 0; i < policy.floor_variance.size(); ++i) {
    const double v = policy.floor_variance(i);
    if (!(v >= 0.0 && std::isfinite(v))) return "covariance floor values must be >= 0";
  }
  return "";
}

}  // namespace state
}  // namespace fusion_core
