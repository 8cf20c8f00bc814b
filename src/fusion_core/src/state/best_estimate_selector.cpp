#include "fusion_core/state/best_estimate_selector.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fusion_core {
namespace state {

bool isUsable(const PlanarEstimate& estimate) {
  if (!estimate.mean.allFinite() || !estimate.covariance.allFinite() ||
      !std::isfinite(estimate.stamp)) {
    return false;
  }
  const Eigen::Matrix3d& p = estimate.covariance;
  if (!p.isApprox(p.transpose(), 1e-9)) {
    return false;
  }
  Eigen::LLT<Eigen::Matrix3d> llt(p);
  return llt.info() == Eigen::Success;
}

std::optional<std::size_t> selectMinDeterminant(const std::vector<PlanarEstimate>& estimates) {
  std::optional<std::size_t> best;
  double best_det = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < estimates.size(); ++i) {
    if (!isUsable(estimates[i])) {
      continue;
    }
    const double det = estimates[i].covariance.determinant();
    if (det < best_det) {
      best_det = det;
      best = i;
    }
  }
  return best;
}

BestEstimateSelector::BestEstimateSelector(double max_age) : max_age_(max_age) {}

bool BestEstimateSelector::offer(const PlanarEstimate& estimate) {
  if (!isUsable(estimate)) {
    ++rejected_;
    return false;
  }
  auto it = latest_.find(estimate.node);
  if (it != latest_.end() && estimate.stamp < it->second.stamp) {
    ++rejected_;
    return false;
  }
  latest_[estimate.node] = estimate;
  return true;
}

std::optional<PlanarEstimate> BestEstimateSelector::best() const {
  double newest = -std::numeric_limits<double>::infinity();
  for (const auto& entry : latest_) {
    newest = std::max(newest, entry.second.stamp);
  }
  std::vector<PlanarEstimate> fresh;
  for (const auto& entry : latest_) {
    if (newest - entry.second.stamp <= max_age_) {
      fresh.push_back(entry.second);
    }
  }
  const auto index = selectMinDeterminant(fresh);
  if (!index) {
    return std::nullopt;
  }
  return fresh[*index];
}

}  // namespace state
}  // namespace fusion_core
