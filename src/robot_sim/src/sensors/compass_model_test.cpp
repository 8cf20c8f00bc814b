#include "robot_sim/sensors/compass_model.h"

#include <gtest/gtest.h>

namespace robot_sim {
namespace {

TEST(CompassModel, HeadingsFollowTheNauticalConvention) {
  EXPECT_NEAR(trueHeadingDeg(0.0), 90.0, 1e-12);      // facing east (+x)
  EXPECT_NEAR(trueHeadingDeg(M_PI / 2), 0.0, 1e-12);  // facing north (+y)
  EXPECT_NEAR(trueHeadingDeg(-M_PI / 2), 180.0, 1e-12);
  EXPECT_NEAR(trueHeadingDeg(M_PI), 270.0, 1e-12);
  // East variation: magnetic north lies east of true north, headings read smaller.
  EXPECT_NEAR(magneticHeadingDeg(10.0, 3.0), 7.0, 1e-12);
  EXPECT_NEAR(magneticHeadingDeg(1.0, 3.0), 358.0, 1e-12);
}

TEST(CompassModel, SensesVariationDeviationAndDisturbances) {
  CompassParameters p;
  p.deviation =
      robot_driver::compass::DeviationTable({{0, 2.0}, {90, 3.0}, {180, -1.0}, {270, 0.0}});
  CompassModel m(p);
  MagneticField field(-2.0, {{"steel", {10, 10}, 2.0, 8.0}});
  // Facing east: true 90, magnetic 92. The sensor reads s with s + deviation(s) = 92; below
  // 90 the deviation grows from 2 at 0 to 3 at 90, so s + 2 + s / 90 = 92.
  const double sensed = m.sensedHeadingDeg(0.0, {0, 0}, field);
  EXPECT_NEAR(sensed + p.deviation.deviation(sensed), 92.0, 1e-9);
  EXPECT_NEAR(sensed, 90.0 / (1.0 + 1.0 / 90.0), 1e-9);
  EXPECT_NEAR(m.sensedHeadingDeg(0.0, {10, 10}, field), sensed + 8.0, 1e-9);
}

TEST(CompassModel, LagsAsAFirstOrderSystem) {
  CompassParameters p;
  p.time_constant = 4.0;
  p.noise_stddev_deg = 0.0;
  p.resolution_deg = 0.0;
  CompassModel m(p);
  m.start(0.0);
  for (int i = 0; i < 400; ++i) m.integrate(0.01, 90.0);  // a 90 degree step, 4 s later
  EXPECT_NEAR(m.laggedHeadingDeg(), 90.0 * (1 - std::exp(-1.0)), 0.01);
  // Across north, the short way round.
  m.start(350.0);
  for (int i = 0; i < 4000; ++i) m.integrate(0.01, 10.0);
  EXPECT_NEAR(m.laggedHeadingDeg(), 10.0 - 20.0 * std::exp(-10.0), 0.01);
}

TEST(CompassModel, ReadingsHaveTheConfiguredNoiseAndResolution) {
  CompassParameters p;
  p.noise_stddev_deg = 1.0;
  p.resolution_deg = 0.1;
  CompassModel m(p);
  m.start(180.0);
  RandomStream r(1, "compass");
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double h = m.read(r);
    EXPECT_NEAR(h * 10, std::round(h * 10), 1e-6);
    sum += h - 180;
    sum2 += (h - 180) * (h - 180);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(std::sqrt(sum2 / n), 1.0, 0.02);
  EXPECT_NEAR(m.read(r, 10.0), 190.0, 5.0);
}

}  // namespace
}  // namespace robot_sim
