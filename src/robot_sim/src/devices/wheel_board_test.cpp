#include "robot_sim/devices/wheel_board.h"

#include <gtest/gtest.h>

#include "../testing/test_worlds.h"

namespace robot_sim {
namespace {

class WheelBoardTest : public ::testing::Test {
 protected:
  RobotDescription robot = loadRobotDescription(testing::robotDescriptionFile());
  World world{testing::room(60.0), SurfaceParameters{}, {}};
  MotionParameters still;
  WheelBoardTest() {
    still.speed_noise_stddev = 0;
    still.slip_stddev = 0;
  }
  void drive(DiffDrive& d, double seconds) {
    for (int i = 0; i < static_cast<int>(seconds * 100); ++i) {
      d.tick(0.01, world);
      d.integrate(0.01);
    }
  }
};

TEST_F(WheelBoardTest, CountsQuadratureStepsAndWrapsAt16Bits) {
  WheelBoard board(robot, WheelBoardParameters{}, 1);
  EXPECT_EQ(board.countFor(2 * M_PI, 1), 2000);
  EXPECT_EQ(board.countFor(-2 * M_PI, 1), -2000);
  EXPECT_EQ(board.countFor(2 * M_PI, -1), -2000);
  DiffDrive d(robot, still, {5, 30, 0}, 1);
  d.command(1.0, -1.0);  // spin on the spot at full speed
  drive(d, 25.0);        // ~ 79500 counts: the counters wrap
  FaultSchedule none;
  const auto r = board.read({25.0, world, d, none});
  ASSERT_TRUE(r);
  const int64_t left = board.countFor(d.leftAngle(), 1), right = board.countFor(d.rightAngle(), 1);
  EXPECT_GT(left, 65536);
  EXPECT_EQ(r->left_count, static_cast<uint16_t>(left & 0xFFFF));
  EXPECT_EQ(r->right_count, static_cast<uint16_t>(right & 0xFFFF));
  EXPECT_NEAR(r->left_speed, 1.0, 0.03);
  EXPECT_NEAR(r->right_speed, -1.0, 0.03);
}

TEST_F(WheelBoardTest, FaultsSilenceFreezeAndBias) {
  WheelBoard board(robot, WheelBoardParameters{}, 1);
  DiffDrive d(robot, still, {5, 30, 0}, 1);
  d.command(0.5, 0.5);
  const FaultSchedule faults({{"wheels", FaultType::kSilent, 1, 2},
                              {"encoders", FaultType::kStuck, 3, 4},
                              {"dynamos", FaultType::kBias, 5, 6, 0.25}});
  drive(d, 0.5);
  EXPECT_TRUE(board.read({0.5, world, d, faults}));
  EXPECT_FALSE(board.read({1.5, world, d, faults}));
  drive(d, 2.5);
  const auto before = board.read({2.99, world, d, faults});
  drive(d, 0.5);
  const auto stuck = board.read({3.5, world, d, faults});
  EXPECT_EQ(stuck->left_count, before->left_count);
  drive(d, 1.0);
  const auto after = board.read({4.5, world, d, faults});
  EXPECT_NE(after->left_count, before->left_count);
  drive(d, 1.0);
  const auto biased = board.read({5.5, world, d, faults});
  EXPECT_NEAR(biased->left_speed, 0.75, 0.03);
}

TEST_F(WheelBoardTest, GlitchesFlipOneBit) {
  WheelBoardParameters p;
  p.glitch_probability = 1.0;
  WheelBoard board(robot, p, 1);
  WheelBoard clean(robot, WheelBoardParameters{}, 1);
  DiffDrive d(robot, still, {5, 30, 0}, 1);
  FaultSchedule none;
  const auto a = board.read({0, world, d, none}), b = clean.read({0, world, d, none});
  const unsigned diff = (a->left_count ^ b->left_count) | (a->right_count ^ b->right_count);
  EXPECT_EQ(__builtin_popcount(diff), 1);
  EXPECT_EQ(board.glitches(), 1u);
}

}  // namespace
}  // namespace robot_sim
