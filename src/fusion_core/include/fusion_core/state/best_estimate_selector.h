#pragma once
// Best-estimate selection (thesis 3.5.3): the "distri" actor does no fusion; it keeps the
// latest estimate of every state-fusion node and forwards the most precise one.

#include <Eigen/Core>

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fusion_core {
namespace state {

// A node's estimate of the common state (x, y, yaw).
struct PlanarEstimate {
  std::string node;
  double stamp = 0.0;  // s
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
};

// True when mean and covariance are finite and the covariance is symmetric positive definite.
bool isUsable(const PlanarEstimate& estimate);

// Index of the usable estimate with the smallest covariance determinant (the volume of its
// error ellipsoid), or nothing if none is usable. Ties go to the earlier index.
std::optional<std::size_t> selectMinDeterminant(const std::vector<PlanarEstimate>& estimates);

// Bhattacharyya distance between two Gaussians (thesis Table "3-7", Chernoff with s = 1/2):
//   1/8 d^T ((S1 + S2)/2)^-1 d + 1/2 ln(|(S1 + S2)/2| / sqrt(|S1| |S2|)),
// with the heading difference of d wrapped to (-pi, pi].
double bhattacharyyaDistance(const Eigen::Vector3d& m1, const Eigen::Matrix3d& s1,
                             const Eigen::Vector3d& m2, const Eigen::Matrix3d& s2);

// The reference of the Bhattacharyya rule (3.5.3): the mean of the usable estimates (heading:
// circular mean) and, as its covariance Sigma_x (which the thesis leaves open), the
// covariance of the equal-weight mixture of the estimates: mean of the covariances plus the
// spread of the means. Nothing if no estimate is usable.
std::optional<PlanarEstimate> mixtureReference(const std::vector<PlanarEstimate>& estimates);

// Index of the usable estimate closest, in Bhattacharyya distance, to the reference: the
// "majority" choice, robust to one node reporting a wrong state with a tiny covariance.
std::optional<std::size_t> selectBhattacharyya(const std::vector<PlanarEstimate>& estimates);

enum class EstimateSelection { kMinDeterminant, kBhattacharyya };

class BestEstimateSelector {
 public:
  // max_age: an estimate older than the newest one held by more than this is not a candidate,
  // so a node that stopped sending cannot stay selected.
  explicit BestEstimateSelector(double max_age,
                                EstimateSelection rule = EstimateSelection::kMinDeterminant);

  // Keeps the estimate as its node's latest. Rejects (and counts) estimates that are not
  // usable or are older than the one already held for that node.
  bool offer(const PlanarEstimate& estimate);

  // The selected estimate among the fresh ones.
  std::optional<PlanarEstimate> best() const;

  std::size_t rejected() const { return rejected_; }
  EstimateSelection rule() const { return rule_; }
  std::size_t nodes() const { return latest_.size(); }

 private:
  double max_age_;
  EstimateSelection rule_;
  std::map<std::string, PlanarEstimate> latest_;
  std::size_t rejected_ = 0;
};

}  // namespace state
}  // namespace fusion_core
