#include "fusion_core/state/best_estimate_selector.h"

#include "fusion_core/state/state_types.h"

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

double bhattacharyyaDistance(const Eigen::Vector3d& m1, const Eigen::Matrix3d& s1,
                             const Eigen::Vector3d& m2, const Eigen::Matrix3d& s2) {
  Eigen::Vector3d d = m1 - m2;
  d(2) = wrapAngle(d(2));
  const Eigen::Matrix3d s = 0.5 * (s1 + s2);
  Eigen::LLT<Eigen::Matrix3d> llt(s);
  const double mahalanobis = d.dot(llt.solve(d));
  // Log-determinants from the Cholesky factors, stable for small covariances.
  auto log_det = [](const Eigen::Matrix3d& m) {
    Eigen::LLT<Eigen::Matrix3d> f(m);
    return 2.0 * f.matrixL().toDenseMatrix().diagonal().array().log().sum();
  };
  return mahalanobis / 8.0 + 0.5 * (log_det(s) - 0.5 * (log_det(s1) + log_det(s2)));
}

std::optional<PlanarEstimate> mixtureReference(const std::vector<PlanarEstimate>& estimates) {
  std::vector<const PlanarEstimate*> usable;
  for (const auto& e : estimates) {
    if (isUsable(e)) usable.push_back(&e);
  }
  if (usable.empty()) return std::nullopt;
  const double n = static_cast<double>(usable.size());
  PlanarEstimate ref;
  ref.node = "mean";
  ref.mean.setZero();
  ref.covariance.setZero();
  double c = 0.0, s = 0.0;
  for (const auto* e : usable) {
    ref.mean.head<2>() += e->mean.head<2>() / n;
    c += std::cos(e->mean(2));
    s += std::sin(e->mean(2));
    ref.stamp = std::max(ref.stamp, e->stamp);
  }
  ref.mean(2) = std::atan2(s, c);
  for (const auto* e : usable) {
    Eigen::Vector3d d = e->mean - ref.mean;
    d(2) = wrapAngle(d(2));
    ref.covariance += (e->covariance + d * d.transpose()) / n;
  }
  return ref;
}

std::optional<std::size_t> selectBhattacharyya(const std::vector<PlanarEstimate>& estimates) {
  const auto ref = mixtureReference(estimates);
  if (!ref) return std::nullopt;
  std::optional<std::size_t> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < estimates.size(); ++i) {
    if (!isUsable(estimates[i])) continue;
    const double d = bhattacharyyaDistance(estimates[i].mean, estimates[i].covariance, ref->mean,
                                           ref->covariance);
    if (d < best_distance) {
      best_distance = d;
      best = i;
    }
  }
  return best;
}

BestEstimateSelector::BestEstimateSelector(double max_age, EstimateSelection rule)
    : max_age_(max_age), rule_(rule) {}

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
  const auto index = rule_ == EstimateSelection::kBhattacharyya ? selectBhattacharyya(fresh)
                                                                : selectMinDeterminant(fresh);
  if (!index) {
    return std::nullopt;
  }
  return fresh[*index];
}

}  // namespace state
}  // namespace fusion_core
