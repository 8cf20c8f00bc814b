// NEES / NIS consistency of the distributed filter over Monte-Carlo runs (digest 18): on data
// drawn from the filter's own model, the run-averaged NEES and NIS must stay within the
// two-sided 95% chi-square bounds, and leave them when the filter is mistuned.
#include "fusion_core/state/chi_square.h"
#include "fusion_core/state/local_filter_node.h"

#include <gtest/gtest.h>

#include <random>

namespace fusion_core {
namespace state {
namespace {

using HeadingNode = LocalFilterNode<CommonLayout, CompassObservation<CommonLayout>, 3>;
using PoseNode = LocalFilterNode<CommonLayout, PoseObservation<CommonLayout>, 3>;

struct Consistency {
  double nees_inside = 0.0;  // fraction of steps whose mean NEES is inside the bounds
  double nis_inside = 0.0;
};

// runs x steps; filter_r_scale scales the R the filters assume (1 = matched).
Consistency monteCarlo(int runs, int steps, double filter_r_scale) {
  const double dt = 0.1;
  StateMatrix<3> W = StateMatrix<3>::Zero();
  W.diagonal() << 0.02, 0.02, 0.01;
  ProcessModelParameters params;
  params.noise_scaling = NoiseScaling::kDt;
  const ProcessModel<CommonLayout> model(params, W);
  const Eigen::Matrix<double, 1, 1> R_heading(0.02 * 0.02);
  const Eigen::Matrix3d R_pose =
      Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.05 * 0.05).asDiagonal();
  NodeOptions options;
  options.internal_gate = ChiSquareGate(1.0);
  options.external_gate = ChiSquareGate(1.0);
  const StateVector<3> x0(1.0, -1.0, 0.5);
  const StateMatrix<3> P0 = StateMatrix<3>::Identity() * 0.1;
  std::vector<double> nees(steps, 0.0), nis(steps, 0.0);
  std::mt19937 rng(2024);
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::LLT<StateMatrix<3>> w_chol(W * dt);
  const Eigen::LLT<StateMatrix<3>> p0_chol(P0);
  for (int run = 0; run < runs; ++run) {
    HeadingNode heading(0, "heading", options, model, {}, R_heading * filter_r_scale, x0, P0);
    PoseNode pose(1, "pose", options, model, {}, R_pose * filter_r_scale, x0, P0);
    heading.reset(0.0);
    pose.reset(0.0);
    StateVector<3> truth = x0 + p0_chol.matrixL() * StateVector<3>(n(rng), n(rng), n(rng));
    for (int k = 0; k < steps; ++k) {
      const Control u{0.8, 0.3 * std::sin(0.05 * k)};
      heading.addControl(k * dt, u);
      pose.addControl(k * dt, u);
      StateMatrix<3> unused = StateMatrix<3>::Zero();
      model.propagate(truth, unused, u, dt);
      truth += w_chol.matrixL() * StateVector<3>(n(rng), n(rng), n(rng));
      truth(2) = wrapAngle(truth(2));
      const double t = (k + 1) * dt;
      SensorReading zh, zp;
      zh.slot = zp.slot = k;
      zh.stamp = zp.stamp = t;
      zh.z = MeasurementVector::Constant(1, wrapAngle(truth(2) + 0.02 * n(rng)));
      zp.z = Eigen::Vector3d(truth(0) + 0.05 * n(rng), truth(1) + 0.05 * n(rng),
                             wrapAngle(truth(2) + 0.05 * n(rng)));
      Contribution<3> ch, cp;
      heading.observe(zh, &ch);
      // The NIS of the pose reading against the pose node's prior.
      pose.observe(zp, &cp);
      nis[k] += pose.stats().last_nis / runs;
      heading.receive(cp);
      pose.receive(ch);
      heading.assimilate();
      pose.assimilate();
      StateVector<3> e = heading.mean() - truth;
      e(2) = wrapAngle(e(2));
      nees[k] += e.dot(heading.covariance().ldlt().solve(e)) / runs;
    }
  }
  const double lo = chiSquareQuantile(0.025, 3 * runs) / runs;
  const double hi = chiSquareQuantile(0.975, 3 * runs) / runs;
  Consistency c;
  for (int k = 0; k < steps; ++k) {
    c.nees_inside += (nees[k] >= lo && nees[k] <= hi) ? 1.0 / steps : 0.0;
    c.nis_inside += (nis[k] >= lo && nis[k] <= hi) ? 1.0 / steps : 0.0;
  }
  return c;
}

TEST(Consistency, NeesAndNisStayWithinChiSquareBounds) {
  const Consistency matched = monteCarlo(40, 150, 1.0);
  EXPECT_GT(matched.nees_inside, 0.85);
  EXPECT_GT(matched.nis_inside, 0.85);
  // The test can fail: a filter that believes its sensors 4x better is overconfident.
  const Consistency overconfident = monteCarlo(40, 150, 0.25);
  EXPECT_LT(overconfident.nees_inside, 0.5);
  EXPECT_LT(overconfident.nis_inside, 0.5);
}

}  // namespace
}  // namespace state
}  // namespace fusion_core
