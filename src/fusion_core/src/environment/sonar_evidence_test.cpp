#include "fusion_core/environment/sonar_evidence.h"

#include "fusion_core/environment/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <utility>

namespace fusion_core::environment {
namespace {

const double kHalfCone = 12.5 * M_PI / 180.0;

RangeReading reading(double range, SensorPose pose = {0.05, 0.05, 0.0}) {
  RangeReading r;
  r.range = range;
  r.pose = pose;
  return r;
}

SonarEvidence identityEvidence(bool no_echo_is_free = true) {
  RangeEvidenceParams p;
  p.no_echo_is_free = no_echo_is_free;
  return SonarEvidence(p, ReliabilityLookup());
}

TEST(SonarEvidence, ArcAtTheMeasuredRangeAndFreeSpaceInside) {
  const GridGeometry g(0.1);
  SonarEvidence evidence = identityEvidence();
  for (double yaw : {0.0, 1.0, -2.5}) {
    const SensorPose pose{0.05, 0.05, yaw};
    ReadingStatus status;
    const auto cells = evidence.cells(g, reading(2.0, pose), &status);
    EXPECT_EQ(status, ReadingStatus::kAccepted);
    std::set<std::pair<int, int>> seen;
    int occupied = 0, free = 0;
    for (const CellEvidence& e : cells) {
      EXPECT_TRUE(seen.insert({e.cell.x, e.cell.y}).second) << "cell twice";
      EXPECT_LE(e.distance, 2.05f + 1e-5f);
      EXPECT_LE(std::fabs(e.off_axis_angle), kHalfCone + 1e-6);
      if (e.kind == EvidenceKind::kOccupied) {
        ++occupied;
        EXPECT_GE(e.distance, 1.95f - 1e-5f);
        EXPECT_NEAR(e.log_ratio, std::log(0.7 / 0.2), 1e-6);
      } else {
        ++free;
        EXPECT_LT(e.distance, 1.95f);
        EXPECT_NEAR(e.log_ratio, std::log(0.2 / 0.7), 1e-6);
      }
    }
    // Every cell of the cone up to the arc's far edge is observed: the free part and the arc.
    int cone = 0;
    for (ConeIterator it(g, pose, kHalfCone, 2.05); !it.isPastEnd(); ++it) {
      ++cone;
      EXPECT_TRUE(seen.count({it->index.x, it->index.y}));
    }
    EXPECT_EQ(cone, static_cast<int>(cells.size()));
    EXPECT_GT(occupied, 3);  // the arc is ~2 * 12.5 deg * 2 m / 0.1 m = 8.7 cells long
    EXPECT_GT(free, 50);
  }
  // The cell on the axis at the measured range is occupied.
  bool on_axis = false;
  for (const CellEvidence& e : evidence.cells(g, reading(2.0))) {
    if (e.cell == g.cellOf(2.05, 0.05)) on_axis = e.kind == EvidenceKind::kOccupied;
  }
  EXPECT_TRUE(on_axis);
}

TEST(SonarEvidence, ArcThicknessIsConfigurable) {
  const GridGeometry g(0.1);
  RangeEvidenceParams p;
  p.arc_thickness = 0.4;
  SonarEvidence thick(p, ReliabilityLookup());
  SonarEvidence thin = identityEvidence();
  auto countOccupied = [&](SonarEvidence& e) {
    int n = 0;
    for (const CellEvidence& c : e.cells(g, reading(2.0))) n += c.kind == EvidenceKind::kOccupied;
    return n;
  };
  EXPECT_GT(countOccupied(thick), 3 * countOccupied(thin));
}

TEST(SonarEvidence, NoEchoClearsTheConeOrNothing) {
  const GridGeometry g(0.1);
  SonarEvidence evidence = identityEvidence(true);
  for (double range : {static_cast<double>(INFINITY), 5.0}) {
    ReadingStatus status;
    const auto cells = evidence.cells(g, reading(range), &status);
    EXPECT_EQ(status, ReadingStatus::kNoEcho);
    ASSERT_FALSE(cells.empty());
    float farthest = 0.0f;
    for (const CellEvidence& e : cells) {
      EXPECT_EQ(e.kind, EvidenceKind::kFree);
      farthest = std::max(farthest, e.distance);
    }
    EXPECT_GT(farthest, 4.9f);
    EXPECT_LE(farthest, 5.0f + 1e-5f);
  }
  EXPECT_EQ(evidence.counters().no_echo, 2u);
  SonarEvidence ignoring = identityEvidence(false);
  ReadingStatus status;
  EXPECT_TRUE(ignoring.cells(g, reading(INFINITY), &status).empty());
  EXPECT_EQ(status, ReadingStatus::kNoEcho);
  EXPECT_EQ(ignoring.counters().no_echo, 1u);
}

TEST(SonarEvidence, ArcOnlyWhenFreeSpaceIsOff) {
  const GridGeometry g(0.1);
  RangeEvidenceParams p;
  p.free_space = false;
  SonarEvidence arc_only(p, ReliabilityLookup());
  SonarEvidence full = identityEvidence();
  const auto arc = arc_only.cells(g, reading(2.0));
  int full_occupied = 0;
  for (const CellEvidence& e : full.cells(g, reading(2.0))) {
    full_occupied += e.kind == EvidenceKind::kOccupied;
  }
  ASSERT_FALSE(arc.empty());
  for (const CellEvidence& e : arc) EXPECT_EQ(e.kind, EvidenceKind::kOccupied);
  EXPECT_EQ(static_cast<int>(arc.size()), full_occupied);
  EXPECT_TRUE(arc_only.cells(g, reading(INFINITY)).empty());  // no echo: nothing to report
}

TEST(SonarEvidence, RejectsAndCountsBadReadings) {
  const GridGeometry g(0.1);
  SonarEvidence evidence = identityEvidence();
  struct Case {
    double range;
    ReadingStatus status;
  };
  const Case cases[] = {{NAN, ReadingStatus::kRejectedNaN},
                        {-1.0, ReadingStatus::kRejectedNegative},
                        {0.1, ReadingStatus::kRejectedOutOfLimits},
                        {6.0, ReadingStatus::kRejectedOutOfLimits},
                        {-INFINITY, ReadingStatus::kRejectedOutOfLimits}};
  for (const Case& c : cases) {
    ReadingStatus status;
    EXPECT_TRUE(evidence.cells(g, reading(c.range), &status).empty());
    EXPECT_EQ(status, c.status) << c.range;
  }
  RangeReading bad_pose = reading(1.0, {NAN, 0.0, 0.0});
  RangeReading bad_fov = reading(1.0);
  bad_fov.field_of_view = 0.0;
  RangeReading bad_limits = reading(1.0);
  bad_limits.max_range = 0.2;
  for (const RangeReading& r : {bad_pose, bad_fov, bad_limits}) {
    ReadingStatus status;
    EXPECT_TRUE(evidence.cells(g, r, &status).empty());
    EXPECT_EQ(status, ReadingStatus::kRejectedBadGeometry);
  }
  const EvidenceCounters& n = evidence.counters();
  EXPECT_EQ(n.rejected_nan, 1u);
  EXPECT_EQ(n.rejected_negative, 1u);
  EXPECT_EQ(n.rejected_out_of_limits, 3u);
  EXPECT_EQ(n.rejected_bad_geometry, 3u);
  EXPECT_EQ(n.rejected(), 8u);
  EXPECT_EQ(n.accepted, 0u);
  EXPECT_EQ(n.cells, 0u);
  evidence.cells(g, reading(1.0));
  EXPECT_EQ(evidence.counters().accepted, 1u);
  EXPECT_GT(evidence.counters().cells, 0u);
}

TEST(SonarEvidence, ReliabilityComesFromTheModelAtEachCellsDistanceAndAngle) {
  const GridGeometry g(0.1);
  // A model whose hit falls with range and angle, so every cell's value is distinguishable.
  auto model = [](double r, double a) {
    return Reliability{static_cast<float>(0.95 - 0.08 * r - 0.5 * a), 0.05f};
  };
  const ReliabilityLookup lookup(model, 5.1, kHalfCone);
  SonarEvidence evidence(RangeEvidenceParams{}, lookup);
  const auto cells = evidence.cells(g, reading(4.0));
  ASSERT_GT(cells.size(), 100u);
  for (const CellEvidence& e : cells) {
    const Reliability r = e.reliability.value();
    EXPECT_NEAR(r.hit, model(e.distance, std::fabs(e.off_axis_angle)).hit, 0.006) << e.distance;
    EXPECT_NEAR(r.false_alarm, 0.05f, 0.003f);
    EXPECT_EQ(e.reliability, lookup.at(e.distance, e.off_axis_angle));
  }
}

// A Range whose cone is wider and longer than the table the sensor's model was tabulated for
// (25 deg, 5 m): the table is rebuilt from the model to cover it, so every cell gets the model's
// value at its own distance and angle, not the table edge's.
TEST(SonarEvidence, AReadingBeyondTheTableExtendsIt) {
  const GridGeometry g(0.1);
  auto model = std::make_shared<SonarModel>();
  SonarEvidence evidence(RangeEvidenceParams{},
                         ReliabilityLookup::fromModel(model, 5.05, kHalfCone));
  RangeReading wide = reading(7.0);
  wide.field_of_view = 40.0 * M_PI / 180.0;
  wide.max_range = 8.0;
  const auto cells = evidence.cells(g, wide);
  EXPECT_EQ(evidence.counters().accepted, 1u);
  EXPECT_EQ(evidence.counters().table_extensions, 1u);
  EXPECT_GE(evidence.reliability().maxRange(), 8.05);
  EXPECT_GE(evidence.reliability().maxAngle(), 20.0 * M_PI / 180.0);
  int beyond = 0;
  for (const CellEvidence& e : cells) {
    const Reliability r = model->reliability(e.distance, e.off_axis_angle);
    EXPECT_NEAR(e.reliability.value().hit, r.hit, 0.006) << e.distance << " " << e.off_axis_angle;
    EXPECT_NEAR(e.reliability.value().false_alarm, r.false_alarm, 0.006) << e.distance;
    if (e.distance > 5.1f || std::fabs(e.off_axis_angle) > kHalfCone + 0.01f) ++beyond;
  }
  EXPECT_GT(beyond, 100);  // the test covers cells the old table clamped
  // A float32 field of view (sensor_msgs/Range) a hair over the table is inside it.
  SonarEvidence exact(RangeEvidenceParams{}, ReliabilityLookup::fromModel(model, 5.05, kHalfCone));
  RangeReading rounded = reading(2.0);
  rounded.field_of_view = static_cast<float>(2.0 * kHalfCone);
  ASSERT_GT(rounded.field_of_view, 2.0 * kHalfCone);
  exact.cells(g, rounded);
  EXPECT_EQ(exact.counters().table_extensions, 0u);
  // Covered now: the next such reading does not rebuild it.
  evidence.cells(g, wide);
  EXPECT_EQ(evidence.counters().table_extensions, 1u);
  // A reading no table can hold (1e6 m) is rejected and counted, not clamped.
  RangeReading absurd = reading(1.0);
  absurd.max_range = 1.0e6;
  ReadingStatus status;
  EXPECT_TRUE(evidence.cells(g, absurd, &status).empty());
  EXPECT_EQ(status, ReadingStatus::kRejectedBadGeometry);
  EXPECT_EQ(evidence.counters().rejected_bad_geometry, 1u);
}

TEST(SonarEvidence, RejectsInvalidParameters) {
  RangeEvidenceParams p;
  p.occupied = {0.0, 0.2};
  EXPECT_THROW(SonarEvidence(p, ReliabilityLookup()), std::invalid_argument);
  p = RangeEvidenceParams{};
  p.arc_thickness = -0.1;
  EXPECT_THROW(SonarEvidence(p, ReliabilityLookup()), std::invalid_argument);
  EXPECT_THROW(ReliabilityLookup(Reliability{1.5f, 0.0f}), std::invalid_argument);
  EXPECT_THROW(ReliabilityLookup(
                   [](double, double) {
                     return Reliability{0.5f, -0.1f};
                   },
                   1.0, 1.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace fusion_core::environment
