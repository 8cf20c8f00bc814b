#include "robot_sim/devices/sonar_belt.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../testing/test_worlds.h"
#include "robot_driver/boards/sonar_board.h"
#include "robot_driver/emulation/reading_encoding.h"
#include "robot_driver/protocol/frame.h"
#include "robot_driver/sonar/range_limits.h"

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

// End to end: an obstacle in the dead zone, through the belt, the board emulator's frame and
// the driver's sonar board handler, reaches the published Range as -Inf (REP-117 "too close"),
// never +Inf ("nothing there").
TEST(SonarBelt, AnObstacleInTheDeadZoneReachesTheDriverAsTooClose) {
  const RobotDescription robot = loadRobotDescription(testing::robotDescriptionFile());
  SonarParameters p;
  p.half_angle = robot.sonar_belt.field_of_view / 2;
  p.min_range = robot.sonar_belt.min_range;
  p.spurious_probability = 0.5;  // a false echo never hides the near one
  SonarBelt belt(robot, p, Pattern::kCircular, 1);
  OccupancyGrid g = testing::room(6.0);
  testing::fillBox(g, 3.5, 2.5, 3.6, 3.5);  // a box 0.175 m ahead of the front transducer
  World world(g, SurfaceParameters{}, {});
  DiffDrive drive(robot, MotionParameters{}, {3.0, 3.0, 0.0}, 1);
  FaultSchedule none;

  namespace rd = robot_driver;
  std::vector<rd::boards::BeltEcho> decoded;
  rd::boards::SonarBoardConfig board_config;
  board_config.belt_transducers = robot.sonar_belt.transducers.size();
  rd::boards::SonarBoard board(
      board_config,
      {[&](const rd::boards::BeltEcho& e) { decoded.push_back(e); }, nullptr, nullptr});
  for (int k = 0; k < 20; ++k) {
    const DeviceContext c{1.0 + k, world, drive, none};
    const auto reading = belt.fire(0, c);
    ASSERT_TRUE(reading);
    EXPECT_TRUE(reading->echo);
    EXPECT_EQ(reading->range, 0.0);
    const auto bytes = rd::protocol::encodeFrame(
        rd::protocol::BoardId::kSonar, rd::protocol::msg::kBeltEcho, static_cast<uint8_t>(k),
        rd::protocol::encode(rd::emulation::toBeltEcho(*reading, 0.0)));
    board.onBytes(bytes.data(), bytes.size(), c.t);
  }
  ASSERT_EQ(decoded.size(), 20u);
  for (const auto& e : decoded) {
    const auto kind = rd::sonar::classifyRange(e.echo, e.range, robot.sonar_belt.min_range,
                                               robot.sonar_belt.max_range);
    EXPECT_EQ(kind, rd::sonar::RangeClass::kTooClose);
    const float published = rd::sonar::rep117Range(kind, e.range);
    EXPECT_TRUE(std::isinf(published) && published < 0.0f);
  }
  // Moved back out of the dead zone the same box is timed.
  DiffDrive back(robot, MotionParameters{}, {2.7, 3.0, 0.0}, 1);
  const auto timed = belt.fire(0, {30.0, world, back, none});
  ASSERT_TRUE(timed && timed->echo);
  EXPECT_NEAR(timed->range, 3.5 - 2.7 - 0.325, 0.05);
}

}  // namespace
}  // namespace robot_sim
