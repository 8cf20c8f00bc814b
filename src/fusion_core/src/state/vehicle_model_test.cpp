#include "fusion_core/state/vehicle_model.h"

#include "fusion_core/state/process_model.h"
#include "fusion_core/state/state_types.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fusion_core {
namespace state {
namespace {

TEST(VehicleModel, Rep103LeftTurnHasTheRightWheelFaster) {
  const Control u = controlFromWheelSpeeds(0.9, 1.1, 0.5);
  EXPECT_DOUBLE_EQ(u.speed, 1.0);
  EXPECT_NEAR(u.turn_rate, 0.4, 1e-12);  // CCW positive
  PlanarPose p;
  for (int i = 0; i < 100; ++i) p = stepUnicycle(p, u, 0.01);
  EXPECT_GT(p.y, 0.0);  // turned left
  EXPECT_NEAR(p.theta, 0.4, 1e-12);
}

TEST(Angles, WrapToMinusPiPi) {
  EXPECT_DOUBLE_EQ(wrapAngle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrapAngle(-M_PI), M_PI);
  EXPECT_NEAR(wrapAngle(3.0 * M_PI / 2.0), -M_PI / 2.0, 1e-12);
  EXPECT_NEAR(wrapAngle(-7.0), -7.0 + 2.0 * M_PI, 1e-12);
}

TEST(ControlSchedule, KeepsOrderAndTheActiveControl) {
  ControlSchedule s;
  EXPECT_TRUE(s.add(1.0, {1.0, 0.0}));
  EXPECT_TRUE(s.add(3.0, {3.0, 0.0}));
  EXPECT_TRUE(s.add(2.0, {2.0, 0.0}));  // out of order
  EXPECT_FALSE(s.add(std::nan(""), {0.0, 0.0}));
  EXPECT_DOUBLE_EQ(s.at(0.5).speed, 0.0);
  EXPECT_DOUBLE_EQ(s.at(2.5).speed, 2.0);
  EXPECT_DOUBLE_EQ(s.nextChangeAfter(2.0), 3.0);
  s.discardBefore(2.5);
  EXPECT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s.at(2.5).speed, 2.0);
  for (int i = 0; i < 200; ++i) s.add(10.0 + i, {1.0 * i, 0.0});
  EXPECT_EQ(s.size(), ControlSchedule::kCapacity);
  EXPECT_DOUBLE_EQ(s.at(1000.0).speed, 199.0);
}

template <typename Layout>
void expectJacobianMatchesNumerical(const ProcessModel<Layout>& model) {
  constexpr int N = Layout::kDim;
  StateVector<N> x = StateVector<N>::Constant(0.2);
  x(kTheta) = 0.7;
  const Control u{0.8, 0.3};
  const double dt = 0.1;
  StateVector<N> fx = x;
  StateMatrix<N> F = StateMatrix<N>::Identity();
  model.propagate(fx, F, u, dt);  // P = F I F^T, so take F from a unit perturbation instead
  for (int j = 0; j < N; ++j) {
    StateVector<N> xp = x, xm = x;
    xp(j) += 1e-6;
    xm(j) -= 1e-6;
    StateMatrix<N> dummy = StateMatrix<N>::Zero();
    model.propagate(xp, dummy, u, dt);
    model.propagate(xm, dummy, u, dt);
    const StateVector<N> column = (xp - xm) / 2e-6;
    // F is recovered from P' = F F^T only up to rotation; check the mean step directly.
    StateVector<N> x1 = x;
    StateMatrix<N> P1 = StateMatrix<N>::Zero();
    P1(j, j) = 1.0;
    model.propagate(x1, P1, u, dt);
    // P1 = F e_j e_j^T F^T = c c^T with c the j-th column of F.
    for (int i = 0; i < N; ++i) {
      EXPECT_NEAR(P1(i, i), column(i) * column(i), 1e-6) << "state " << i << " col " << j;
    }
  }
}

TEST(ProcessModel, JacobianMatchesNumericalDifferentiation) {
  expectJacobianMatchesNumerical(ProcessModel<SharedLayout>());
  ProcessModelParameters exact;
  exact.compass_discretisation = CompassDiscretisation::kExact;
  expectJacobianMatchesNumerical(ProcessModel<CompassLayout>(exact, StateMatrix<4>::Zero()));
  expectJacobianMatchesNumerical(ProcessModel<OdometerLayout>());
}

TEST(ProcessModel, CompassLagFollowsTheHeadingWithTimeConstantTau) {
  for (auto mode : {CompassDiscretisation::kEuler, CompassDiscretisation::kExact}) {
    ProcessModelParameters params;
    params.compass_discretisation = mode;
    ProcessModel<CompassLayout> model(params, StateMatrix<4>::Zero());
    StateVector<4> x(0, 0, 1.0, 0.0);
    StateMatrix<4> P = StateMatrix<4>::Zero();
    for (int i = 0; i < 400; ++i) model.propagate(x, P, {0.0, 0.0}, 0.01);  // 4 s = tau
    EXPECT_NEAR(x(3), 1.0 - std::exp(-1.0), 2e-3);
  }
  // Across the +-pi seam the lag takes the short way round.
  ProcessModel<CompassLayout> model;
  StateVector<4> x(0, 0, M_PI - 0.05, -M_PI + 0.05);
  StateMatrix<4> P = StateMatrix<4>::Zero();
  model.propagate(x, P, {0.0, 0.0}, 0.4);
  EXPECT_NEAR(wrapAngle(x(3) - (-M_PI + 0.05)), -0.1 * 0.1, 1e-9);
}

TEST(ProcessModel, NoiseScalesWithDtSquaredAsInAppendixD) {
  StateMatrix<3> W = StateMatrix<3>::Zero();
  W.diagonal() << 14, 14, 4;
  ProcessModel<CommonLayout> model(ProcessModelParameters{}, W);
  StateMatrix<3> P = StateMatrix<3>::Zero();
  model.addNoise(P, 0.1);
  EXPECT_NEAR(P(0, 0), 0.14, 1e-12);
  ProcessModelParameters density;
  density.noise_scaling = NoiseScaling::kDt;
  ProcessModel<CommonLayout> continuous(density, W);
  P.setZero();
  continuous.addNoise(P, 0.1);
  EXPECT_NEAR(P(2, 2), 0.4, 1e-12);
}

TEST(ProcessModel, PiecewisePredictionFollowsEveryControlChange) {
  ProcessModel<CommonLayout> model;
  ControlSchedule controls;
  controls.add(0.0, {1.0, 0.0});
  controls.add(1.0, {1.0, M_PI / 2.0});  // quarter turn in 1 s
  controls.add(2.0, {1.0, 0.0});
  StateVector<3> x = StateVector<3>::Zero();
  StateMatrix<3> P = StateMatrix<3>::Identity() * 1e-4;
  predictAcrossControls(model, controls, 0.0, 3.0, x, P);
  // 1 m along x, a quarter turn (Euler segment of 1 s: D along the old heading), 1 m along y.
  EXPECT_NEAR(x(0), 2.0, 1e-12);
  EXPECT_NEAR(x(1), 1.0, 1e-12);
  EXPECT_NEAR(x(2), M_PI / 2.0, 1e-12);
}

}  // namespace
}  // namespace state
}  // namespace fusion_core
