#include "fusion_core/state/observation_models.h"

#include <gtest/gtest.h>

namespace fusion_core {
namespace state {
namespace {

template <typename Observation>
void expectJacobianMatchesNumerical(const Observation& obs, const StateVector<Observation::N>& x) {
  constexpr int N = Observation::N;
  constexpr int M = Observation::M;
  Measurement<M> h;
  Jacobian<M, N> H;
  obs.evaluate(x, h, H);
  for (int j = 0; j < N; ++j) {
    StateVector<N> xp = x, xm = x;
    xp(j) += 1e-6;
    xm(j) -= 1e-6;
    Measurement<M> hp, hm;
    Jacobian<M, N> dummy;
    obs.evaluate(xp, hp, dummy);
    obs.evaluate(xm, hm, dummy);
    Measurement<M> diff = hp - hm;
    wrapRows(diff, Observation::kAngularRows);
    for (int i = 0; i < M; ++i) {
      EXPECT_NEAR(H(i, j), diff(i) / 2e-6, 1e-6) << "row " << i << " col " << j;
    }
  }
}

TEST(ObservationModels, LinearThesisSensorsHaveTheInferredH) {
  StateVector<6> x;
  x << 1, 2, 0.3, 0.25, 0.1, -0.2;
  Measurement<1> hc;
  Jacobian<1, 6> Hc;
  CompassObservation<SharedLayout>().evaluate(x, hc, Hc);
  EXPECT_DOUBLE_EQ(hc(0), 0.25);
  EXPECT_EQ(Hc, (Jacobian<1, 6>() << 0, 0, 0, 1, 0, 0).finished());
  Measurement<3> ho;
  Jacobian<3, 6> Ho;
  OdometerObservation<SharedLayout>().evaluate(x, ho, Ho);
  EXPECT_TRUE(ho.isApprox(Measurement<3>(1.1, 1.8, 0.3)));
  Jacobian<3, 6> expected;
  expected << 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0;
  EXPECT_EQ(Ho, expected);
  Measurement<1> hb;
  Jacobian<1, 3> Hb;
  CompassObservation<CommonLayout>().evaluate(x.head<3>(), hb, Hb);  // no lag state: theta
  EXPECT_DOUBLE_EQ(hb(0), 0.3);
}

TEST(ObservationModels, NonlinearJacobiansMatchNumericalDifferentiation) {
  BeaconRangeObservation<CommonLayout> ranges;
  ranges.geometry.height = 1.2;
  expectJacobianMatchesNumerical(ranges, StateVector<3>(3.0, 4.0, 0.8));
  expectJacobianMatchesNumerical(BeaconRangeObservation<SharedLayout>(),
                                 (StateVector<6>() << 3, 4, -2.5, 0, 0, 0).finished());
  BearingObservation<OdometerLayout, 2> bearings;
  bearings.landmarks = {Eigen::Vector2d(5, 5), Eigen::Vector2d(-3, 1)};
  expectJacobianMatchesNumerical(bearings, (StateVector<5>() << 1, 2, 3.0, 0, 0).finished());
}

TEST(ObservationModels, RangesSeeTheHeadingThroughTheTwoReceivers) {
  BeaconRangeObservation<CommonLayout> ranges;
  Measurement<4> h0, h1;
  Jacobian<4, 3> H;
  ranges.evaluate(StateVector<3>(5, 5, 0.0), h0, H);
  ranges.evaluate(StateVector<3>(5, 5, 0.3), h1, H);
  EXPECT_GT((h1 - h0).norm(), 0.05);
  // Receiver-emitter range by hand: receiver 0 at (5, 5.3), emitter 0 at (0.5, 9.5).
  EXPECT_NEAR(h0(0), std::hypot(4.5, 4.2), 1e-12);
}

TEST(ObservationModels, BearingsAreWrapped) {
  BearingObservation<CommonLayout, 1> bearing;
  bearing.landmarks = {Eigen::Vector2d(-1.0, 0.001)};
  Measurement<1> h;
  Jacobian<1, 3> H;
  bearing.evaluate(StateVector<3>(0, 0, -0.1), h, H);
  EXPECT_GT(h(0), -M_PI);
  EXPECT_LE(h(0), M_PI);
  EXPECT_NEAR(h(0), wrapAngle(M_PI + 0.1), 1e-2);
}

}  // namespace
}  // namespace state
}  // namespace fusion_core
