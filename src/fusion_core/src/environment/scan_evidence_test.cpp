#include "fusion_core/environment/scan_evidence.h"
#include "fusion_core/environment/sensor_model.h"
#include "fusion_core/environment/sonar_evidence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>
#include <utility>
#include <vector>

namespace fusion_core::environment {
namespace {

RangeScan scanOf(const std::vector<float>& ranges, double fov, SensorPose pose = {0, 0, 0}) {
  RangeScan s;
  s.pose = pose;
  s.angle_increment = fov / static_cast<double>(ranges.size());
  s.angle_min = -0.5 * fov + 0.5 * s.angle_increment;
  s.ranges = ranges.data();
  s.count = ranges.size();
  return s;
}

double bearingOf(const RangeScan& s, int i) { return s.angle_min + i * s.angle_increment; }

TEST(VisionScanEvidence, EachCellOnceClassifiedByItsNearestBeam) {
  const GridGeometry g(0.1);
  VisionScanEvidence evidence(RangeEvidenceParams{}, ReliabilityLookup());
  std::vector<float> ranges(64);
  for (std::size_t i = 0; i < ranges.size(); ++i) ranges[i] = 1.0f + 0.05f * i;  // 1 .. 4.15 m
  const double fov = 45.0 * M_PI / 180.0;
  const RangeScan scan = scanOf(ranges, fov, {0.3, -0.2, 0.4});
  ScanOutcome outcome;
  const auto cells = evidence.cells(g, scan, &outcome);
  EXPECT_FALSE(outcome.rejected);
  EXPECT_EQ(outcome.beams_used, ranges.size());
  std::set<std::pair<int, int>> seen;
  int occupied = 0;
  for (const CellEvidence& e : cells) {
    EXPECT_TRUE(seen.insert({e.cell.x, e.cell.y}).second) << "cell twice";
    // Angle from the optical axis (pose yaw): inside the field of view.
    EXPECT_LE(std::fabs(e.off_axis_angle), 0.5 * fov + 1e-5);
    // The nearest beam's range decides.
    int beam =
        static_cast<int>(std::lround((e.off_axis_angle - scan.angle_min) / scan.angle_increment));
    beam = std::max(0, std::min(63, beam));
    EXPECT_NEAR(e.off_axis_angle, bearingOf(scan, beam), 0.5 * scan.angle_increment + 1e-5);
    const float r = ranges[beam];
    if (e.kind == EvidenceKind::kOccupied) {
      ++occupied;
      EXPECT_NEAR(e.distance, r, 0.05f + 1e-5f);
    } else {
      EXPECT_LT(e.distance, r - 0.05f + 1e-5f);
    }
  }
  EXPECT_GT(occupied, 20);
}

TEST(VisionScanEvidence, BadBeamsObserveNothingAndAreCounted) {
  const GridGeometry g(0.1);
  RangeEvidenceParams p;
  p.no_echo_is_free = false;
  VisionScanEvidence evidence(p, ReliabilityLookup());
  std::vector<float> ranges{2.0f, NAN, -1.0f, INFINITY, 2.0f};
  const RangeScan scan = scanOf(ranges, 0.5);
  ScanOutcome outcome;
  const auto cells = evidence.cells(g, scan, &outcome);
  EXPECT_EQ(outcome.beams_used, 2u);
  EXPECT_EQ(outcome.beams_rejected, 2u);
  EXPECT_EQ(evidence.counters().rejected_nan, 1u);
  EXPECT_EQ(evidence.counters().rejected_negative, 1u);
  EXPECT_EQ(evidence.counters().no_echo, 1u);
  EXPECT_EQ(evidence.counters().accepted, 2u);
  for (const CellEvidence& e : cells) {
    // Only the outer beams' sectors (|bearing| >= 0.2 - half increment) carry evidence.
    EXPECT_GE(std::fabs(e.off_axis_angle), 0.2 - 0.05 - 1e-5) << e.off_axis_angle;
  }
  EXPECT_FALSE(cells.empty());
}

TEST(VisionScanEvidence, RejectsMalformedScans) {
  const GridGeometry g(0.1);
  VisionScanEvidence evidence(RangeEvidenceParams{}, ReliabilityLookup());
  std::vector<float> ranges{1.0f, 1.0f};
  RangeScan zero_increment = scanOf(ranges, 0.5);
  zero_increment.angle_increment = 0.0;
  RangeScan empty = scanOf(ranges, 0.5);
  empty.count = 0;
  RangeScan bad_pose = scanOf(ranges, 0.5, {0.0, INFINITY, 0.0});
  for (const RangeScan& s : {zero_increment, empty, bad_pose}) {
    ScanOutcome outcome;
    EXPECT_TRUE(evidence.cells(g, s, &outcome).empty());
    EXPECT_TRUE(outcome.rejected);
  }
  EXPECT_EQ(evidence.counters().rejected_bad_geometry, 3u);
}

// A 270 degree laser scan on a table built for a 45 degree camera: extended, each cell gets the
// model's value at its angle from the sensor's axis.
TEST(VisionScanEvidence, AScanWiderThanTheTableExtendsIt) {
  const GridGeometry g(0.1);
  DecayingReliability wide = defaultVisionReliability();
  wide.field_of_view = kFullCircle;
  auto model = std::make_shared<VisionModel>(wide);
  VisionScanEvidence evidence(RangeEvidenceParams{},
                              ReliabilityLookup::fromModel(model, 5.05, 22.5 * M_PI / 180.0));
  const std::vector<float> ranges(270, 3.0f);
  const RangeScan scan = scanOf(ranges, 270.0 * M_PI / 180.0);
  ScanOutcome outcome;
  const auto cells = evidence.cells(g, scan, &outcome);
  EXPECT_FALSE(outcome.rejected);
  EXPECT_EQ(evidence.counters().table_extensions, 1u);
  int beyond = 0;
  for (const CellEvidence& e : cells) {
    const Reliability r = model->reliability(e.distance, e.off_axis_angle);
    EXPECT_NEAR(e.reliability.value().hit, r.hit, 0.006) << e.off_axis_angle;
    EXPECT_NEAR(e.reliability.value().false_alarm, r.false_alarm, 0.006) << e.off_axis_angle;
    if (std::fabs(e.off_axis_angle) > 0.5f) ++beyond;
  }
  EXPECT_GT(beyond, 100);
}

TEST(VisionScanEvidence, OneBeamScanEqualsASonarReading) {
  // The same machinery: a single beam with the sonar's aperture observes the same cells.
  const GridGeometry g(0.1);
  VisionScanEvidence vision(RangeEvidenceParams{}, ReliabilityLookup());
  SonarEvidence sonar(RangeEvidenceParams{}, ReliabilityLookup());
  std::vector<float> one{2.5f};
  const double fov = 25.0 * M_PI / 180.0;
  const RangeScan scan = scanOf(one, fov, {0.12, 0.34, 0.7});
  RangeReading reading;
  reading.range = 2.5;
  reading.field_of_view = fov;
  reading.pose = scan.pose;
  const auto a = vision.cells(g, scan);
  const auto b = sonar.cells(g, reading);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].cell, b[i].cell);
    EXPECT_EQ(a[i].kind, b[i].kind);
  }
}

}  // namespace
}  // namespace fusion_core::environment
