#include "fusion_core/state/process_model.h"

#include <gtest/gtest.h>

namespace fusion_core {
namespace state {
namespace {

ProcessModelParameters integrated() {
  ProcessModelParameters p;
  p.noise_scaling = NoiseScaling::kIntegrated;
  p.speed_noise_density = 0.02;
  p.turn_rate_noise_density = 0.01;
  return p;
}

// P after predicting over [0, duration] in `steps` equal calls.
template <typename Layout>
StateMatrix<Layout::kDim> predictInSteps(const ProcessModel<Layout>& model,
                                         const ControlSchedule& controls,
                                         StateVector<Layout::kDim> x, int steps, double duration) {
  StateMatrix<Layout::kDim> P = StateMatrix<Layout::kDim>::Identity() * 0.01;
  for (int k = 0; k < steps; ++k) {
    predictAcrossControls(model, controls, duration * k / steps, duration * (k + 1) / steps, x, P);
  }
  return P;
}

template <typename Layout>
double relativeDifference(const StateMatrix<Layout::kDim>& a, const StateMatrix<Layout::kDim>& b) {
  return (a - b).norm() / b.norm();
}

TEST(ProcessModel, IntegratedNoiseIsTheSameInOneStepOrInTen) {
  // Unicycle with the control's own noise, straight at 0.8 m/s heading 0.6 rad.
  ControlSchedule controls;
  controls.add(0.0, {0.8, 0.0});
  StateMatrix<3> W = StateMatrix<3>::Zero();
  W.diagonal() << 0.001, 0.002, 0.003;
  const ProcessModel<CommonLayout> unicycle(integrated(), W);
  const StateVector<3> x0(1.0, 2.0, 0.6);
  const StateMatrix<3> one = predictInSteps(unicycle, controls, x0, 1, 1.0);
  const StateMatrix<3> ten = predictInSteps(unicycle, controls, x0, 10, 1.0);
  EXPECT_LT(relativeDifference<CommonLayout>(ten, one), 1e-12);
  // The heading noise integrates into a cross-track variance growing with dt^3.
  EXPECT_GT(one(1, 1), 0.01 + W(1, 1) * 1.0 + 0.02 * std::sin(0.6) * std::sin(0.6));

  // Velocity layout: speed and yaw rate are states; the yaw-rate noise reaches the position
  // through the heading (the A^2 term).
  StateMatrix<5> Wv = StateMatrix<5>::Zero();
  Wv.diagonal() << 0.0, 0.0, 0.001, 0.3, 0.2;
  const ProcessModel<VelocityLayout> velocity(integrated(), Wv);
  StateVector<5> xv;
  xv << 1.0, 2.0, 0.6, 0.8, 0.0;
  const StateMatrix<5> v_one = predictInSteps(velocity, controls, xv, 1, 1.0);
  const StateMatrix<5> v_ten = predictInSteps(velocity, controls, xv, 10, 1.0);
  EXPECT_LT(relativeDifference<VelocityLayout>(v_ten, v_one), 1e-12);

  // Compass lag (exact exponential; the Gauss-Legendre sum is exact to ~1e-10 here).
  StateMatrix<4> Wc = StateMatrix<4>::Zero();
  Wc.diagonal() << 0.001, 0.001, 0.02, 0.0;
  const ProcessModel<CompassLayout> compass(integrated(), Wc);
  StateVector<4> xc(1.0, 2.0, 0.6, 0.5);
  const StateMatrix<4> c_one = predictInSteps(compass, controls, xc, 1, 0.5);
  const StateMatrix<4> c_ten = predictInSteps(compass, controls, xc, 10, 0.5);
  EXPECT_LT(relativeDifference<CompassLayout>(c_ten, c_one), 1e-9);
}

TEST(ProcessModel, IntegratedNoiseDoesNotDependOnWhereTheControlChanges) {
  // A control change inside the interval: predicting across it in one call or in many gives
  // the same covariance (the prediction is piecewise at the change either way).
  ControlSchedule controls;
  controls.add(0.0, {0.5, 0.0});
  controls.add(0.35, {1.0, 0.0});
  StateMatrix<3> W = StateMatrix<3>::Zero();
  W.diagonal() << 0.001, 0.001, 0.004;
  const ProcessModel<CommonLayout> model(integrated(), W);
  const StateVector<3> x0(0.0, 0.0, 0.0);
  const StateMatrix<3> one = predictInSteps(model, controls, x0, 1, 1.0);
  const StateMatrix<3> many = predictInSteps(model, controls, x0, 7, 1.0);
  EXPECT_LT(relativeDifference<CommonLayout>(many, one), 1e-12);
}

TEST(ProcessModel, TheThesisDtSquaredFormDependsOnTheCallRate) {
  // Why `integrated` exists: appendix D's dt^2 G Q G^T per interval adds a tenth of the
  // noise when the same interval is predicted in ten calls.
  ControlSchedule controls;
  controls.add(0.0, {0.5, 0.0});
  ProcessModelParameters thesis;
  StateMatrix<3> W = StateMatrix<3>::Zero();
  W.diagonal() << 14.0, 14.0, 4.0;
  const ProcessModel<CommonLayout> model(thesis, W);
  const StateVector<3> x0(0.0, 0.0, 0.0);
  const StateMatrix<3> one = predictInSteps(model, controls, x0, 1, 1.0);
  const StateMatrix<3> ten = predictInSteps(model, controls, x0, 10, 1.0);
  EXPECT_NEAR(one(0, 0), 0.01 + 14.0, 1e-12);
  EXPECT_NEAR(ten(0, 0), 0.01 + 1.4, 1e-12);
}

TEST(ProcessModel, VelocityLayoutMovesWithItsOwnSpeed) {
  const ProcessModel<VelocityLayout> model(integrated(), StateMatrix<5>::Zero());
  StateVector<5> x;
  x << 0.0, 0.0, M_PI / 2, 2.0, 0.1;
  StateMatrix<5> P = StateMatrix<5>::Identity();
  model.step(x, P, Control{}, 0.5);  // the control input is ignored in this layout
  EXPECT_NEAR(x(0), 0.0, 1e-12);
  EXPECT_NEAR(x(1), 1.0, 1e-12);
  EXPECT_NEAR(x(2), M_PI / 2 + 0.05, 1e-12);
  EXPECT_NEAR(P(1, 1), 1.0 + 0.25 * 1.0, 1e-12);  // dy/dv = dt sin(theta)
}

}  // namespace
}  // namespace state
}  // namespace fusion_core
