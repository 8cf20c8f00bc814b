#include "robot_driver/compass/heading_converter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace robot_driver {
namespace compass {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(EnuYaw, CardinalDirections) {
  EXPECT_NEAR(enuYawFromHeading(0.0), M_PI / 2, 1e-12);     // north = +y
  EXPECT_NEAR(enuYawFromHeading(90.0), 0.0, 1e-12);         // east = +x
  EXPECT_NEAR(enuYawFromHeading(180.0), -M_PI / 2, 1e-12);  // south
  EXPECT_NEAR(enuYawFromHeading(270.0), M_PI, 1e-12);       // west: +pi, never -pi
  EXPECT_GT(enuYawFromHeading(270.0), 0.0);
  EXPECT_NEAR(enuYawFromHeading(45.0), 45.0 * kDeg, 1e-12);
  EXPECT_NEAR(enuYawFromHeading(315.0), 135.0 * kDeg, 1e-12);
}

TEST(EnuYaw, RoundTripAndRange) {
  for (double h = 0.0; h < 360.0; h += 0.7) {
    const double yaw = enuYawFromHeading(h);
    EXPECT_GT(yaw, -M_PI);
    EXPECT_LE(yaw, M_PI);
    EXPECT_NEAR(headingFromEnuYaw(yaw), h, 1e-9);
  }
}

TEST(DeviationTable, InterpolatesPeriodically) {
  const DeviationTable t({{0.0, 2.0}, {90.0, -2.0}, {180.0, 0.0}, {270.0, 4.0}});
  EXPECT_DOUBLE_EQ(t.deviation(0.0), 2.0);
  EXPECT_DOUBLE_EQ(t.deviation(45.0), 0.0);
  EXPECT_DOUBLE_EQ(t.deviation(315.0), 3.0);  // between 270 (4) and 360 = 0 (2)
  EXPECT_DOUBLE_EQ(t.deviation(-45.0), 3.0);
  EXPECT_DOUBLE_EQ(t.deviation(405.0), 0.0);
  EXPECT_DOUBLE_EQ(t.magneticFromSensor(359.0), std::fmod(359.0 + t.deviation(359.0), 360.0));
}

TEST(DeviationTable, InverseUndoesTheCorrection) {
  const DeviationTable t({{0.0, 2.0}, {30.0, 8.0}, {90.0, -5.0}, {180.0, 0.0}, {300.0, -6.0}});
  for (double s = 0.0; s < 360.0; s += 1.3) {
    const double m = t.magneticFromSensor(s);
    const double back = t.sensorFromMagnetic(m);
    EXPECT_NEAR(std::remainder(back - s, 360.0), 0.0, 1e-9) << s;
  }
}

TEST(DeviationTable, RejectsBadTables) {
  EXPECT_THROW(DeviationTable({{360.0, 0.0}}), std::invalid_argument);
  EXPECT_THROW(DeviationTable({{10.0, 0.0}, {10.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(DeviationTable({{10.0, 50.0}}), std::invalid_argument);
  EXPECT_THROW(DeviationTable({{0.0, 20.0}, {10.0, -20.0}}), std::invalid_argument);  // folds
  EXPECT_NO_THROW(DeviationTable(std::vector<std::pair<double, double>>{}));
}

nmea::HeadingSentence hdg(double h, std::optional<double> dev, std::optional<double> var) {
  nmea::HeadingSentence s;
  s.kind = nmea::HeadingKind::kHdg;
  s.heading_deg = h;
  s.deviation_deg = dev;
  s.variation_deg = var;
  return s;
}

TEST(HeadingConverter, HdgAppliesDeviationThenVariation) {
  ConverterConfig c;
  c.deviation = DeviationTable({{0.0, 1.0}, {180.0, 1.0}});
  c.variation_deg = -2.0;  // 2 degrees west
  const Heading h = convert(hdg(98.3, std::nullopt, std::nullopt), c);
  EXPECT_DOUBLE_EQ(h.sensor_deg, 98.3);
  EXPECT_DOUBLE_EQ(h.magnetic_deg, 99.3);
  EXPECT_NEAR(h.true_deg, 97.3, 1e-12);
  EXPECT_NEAR(h.yaw, (90.0 - 97.3) * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(h.yaw_variance, 0.0175 * 0.0175);
}

TEST(HeadingConverter, SentenceFieldsWinInAutoModeOnly) {
  ConverterConfig c;
  c.deviation = DeviationTable({{0.0, 1.0}});
  c.variation_deg = 5.0;
  const auto s = hdg(98.3, 0.0, -12.6);  // $HCHDG,98.3,0.0,E,12.6,W
  const Heading automatic = convert(s, c);
  EXPECT_NEAR(automatic.true_deg, 98.3 - 12.6, 1e-12);
  c.deviation_source = CorrectionSource::kConfiguration;
  c.variation_source = CorrectionSource::kConfiguration;
  const Heading configured = convert(s, c);
  EXPECT_NEAR(configured.true_deg, 98.3 + 1.0 + 5.0, 1e-12);
}

TEST(HeadingConverter, WrapsThroughNorth) {
  ConverterConfig c;
  c.variation_deg = 3.0;
  const Heading h = convert(hdg(359.0, std::nullopt, std::nullopt), c);
  EXPECT_NEAR(h.true_deg, 2.0, 1e-12);
  EXPECT_NEAR(h.yaw, 88.0 * kDeg, 1e-12);
}

TEST(HeadingConverter, HdmAndHdt) {
  ConverterConfig c;
  c.deviation = DeviationTable({{0.0, 2.0}});
  c.variation_deg = 1.0;
  nmea::HeadingSentence hdm;
  hdm.kind = nmea::HeadingKind::kHdm;
  hdm.heading_deg = 100.0;
  EXPECT_NEAR(convert(hdm, c).true_deg, 103.0, 1e-12);  // treated as the sensor heading
  c.hdm_is_deviation_corrected = true;
  const Heading corrected = convert(hdm, c);
  EXPECT_NEAR(corrected.true_deg, 101.0, 1e-12);
  EXPECT_NEAR(corrected.sensor_deg, 98.0, 1e-12);
  nmea::HeadingSentence hdt;
  hdt.kind = nmea::HeadingKind::kHdt;
  hdt.heading_deg = 270.0;
  const Heading t = convert(hdt, c);
  EXPECT_DOUBLE_EQ(t.true_deg, 270.0);
  EXPECT_NEAR(t.magnetic_deg, 269.0, 1e-12);
  EXPECT_NEAR(t.sensor_deg, 267.0, 1e-12);
  EXPECT_NEAR(t.yaw, M_PI, 1e-12);
}

}  // namespace
}  // namespace compass
}  // namespace robot_driver
