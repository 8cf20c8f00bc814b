#include "planner_quadtree/core/navigation/safety_monitor.h"

#include <gtest/gtest.h>

#include <cmath>

namespace planner_quadtree {
namespace {

TEST(SafetyMonitor, StopsUntilPoseAndSetpointArrive) {
  SafetyMonitor m;
  EXPECT_EQ(m.check(0.0), StopReason::NoPose);
  m.poseReceived(0.0, 0.01, 0.01, 0.01);
  EXPECT_EQ(m.check(0.1), StopReason::NoSetpoint);
  m.setpointReceived(0.1);
  EXPECT_EQ(m.check(0.2), StopReason::None);
}

TEST(SafetyMonitor, WatchdogStalePoseAndUncertainPose) {
  SafetyMonitor m;
  m.poseReceived(0.0, 0.01, 0.01, 0.01);
  m.setpointReceived(0.0);
  m.poseReceived(1.4, 0.01, 0.01, 0.01);
  EXPECT_EQ(m.check(1.6), StopReason::SetpointTimeout);
  m.setpointReceived(1.6);  // setpoints return: it drives again
  EXPECT_EQ(m.check(1.7), StopReason::None);
  EXPECT_EQ(m.check(3.0), StopReason::PoseStale);
  m.poseReceived(3.0, 0.3, 0.01, 0.01);  // 0.55 m std
  m.setpointReceived(3.0);
  EXPECT_EQ(m.check(3.1), StopReason::PoseUncertain);
  m.poseReceived(3.2, 0.01, 0.01, NAN);
  EXPECT_EQ(m.check(3.3), StopReason::PoseUncertain);
  m.poseReceived(3.4, 0.01, 0.01, 0.01);
  EXPECT_EQ(m.check(3.5), StopReason::None);
}

TEST(SafetyMonitor, BumperLatchesUntilReleasedAndReset) {
  SafetyMonitor m;
  m.poseReceived(0.0, 0.01, 0.01, 0.01);
  m.setpointReceived(0.0);
  m.bumper(true);
  EXPECT_EQ(m.check(0.1), StopReason::Bumper);
  EXPECT_FALSE(m.resetBumper());
  m.bumper(false);
  EXPECT_EQ(m.check(0.2), StopReason::Bumper);  // latched
  EXPECT_TRUE(m.resetBumper());
  EXPECT_EQ(m.check(0.3), StopReason::None);
  EXPECT_STRNE(toString(StopReason::Bumper), toString(StopReason::PoseStale));
}

}  // namespace
}  // namespace planner_quadtree
