#include "robot_sim/devices/sonar_belt.h"

#include <gtest/gtest.h>

#include "../testing/test_worlds.h"

namespace robot_sim {
namespace {

using Pattern = robot_driver::emulation::SonarPattern;

TEST(SonarBelt, PatternsChooseTheTransducers) {
  const RobotDescription robot = loadRobotDescription(testing::robotDescriptionFile());
  SonarParameters p;
  SonarBelt belt(robot, p, Pattern::kCircular, 1);
  EXPECT_EQ(belt.nextCycle().size(), 12u);
  belt.setMode(Pattern::kFrontOnly, 3.0);
  EXPECT_EQ(belt.pattern(), Pattern::kCircular);  // applies from the next cycle
  const auto front = belt.nextCycle();
  EXPECT_EQ(front, (std::vector<uint8_t>{0, 1, 2, 3, 9, 10, 11}));  // 7 front transducers
  EXPECT_DOUBLE_EQ(belt.maxRange(), 3.0);
  belt.setMode(Pattern::kAlternating, 99.0);  // clamped to the robot's 5 m
  const auto a = belt.nextCycle(), b = belt.nextCycle();
  EXPECT_EQ(a.size(), 6u);
  EXPECT_EQ(b.size(), 6u);
  EXPECT_NE(a.front() % 2, b.front() % 2);
  EXPECT_DOUBLE_EQ(belt.maxRange(), 5.0);
}

TEST(SonarBelt, EachTransducerLooksOutwardsFromItsMount) {
  const RobotDescription robot = loadRobotDescription(testing::robotDescriptionFile());
  SonarParameters p;
  p.half_angle = robot.sonar_belt.field_of_view / 2;
  p.miss_probability = p.spurious_probability = 0.0;
  p.range_stddev = p.range_stddev_per_metre = 0.0;
  SonarBelt belt(robot, p, Pattern::kCircular, 1);
  World world(testing::room(6.0), SurfaceParameters{}, {});
  DiffDrive drive(robot, MotionParameters{}, {3.0, 3.0, 0.0}, 1);
  FaultSchedule none;
  const DeviceContext c{0.0, world, drive, none};
  const auto front = belt.fire(0, c), left = belt.fire(4, c), rear = belt.fire(6, c);
  ASSERT_TRUE(front && left && rear);
  EXPECT_NEAR(front->range, 5.9 - 3.325, 0.05);  // wall face at 5.9, transducer at x + 0.325
  EXPECT_NEAR(left->range, 5.9 - 3.325, 0.05);
  EXPECT_NEAR(rear->range, 3.0 - 0.325 - 0.1, 0.05);
  EXPECT_FALSE(belt.fire(12, c));
}

}  // namespace
}  // namespace robot_sim
