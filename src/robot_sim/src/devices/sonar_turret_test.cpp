#include "robot_sim/devices/sonar_turret.h"

#include <gtest/gtest.h>

#include "../testing/test_worlds.h"

namespace robot_sim {
namespace {

class SonarTurretTest : public ::testing::Test {
 protected:
  RobotDescription robot = loadRobotDescription(testing::robotDescriptionFile());
  SonarParameters exact() const {
    SonarParameters p;
    p.half_angle = robot.turrets.field_of_view / 2;
    p.miss_probability = p.spurious_probability = 0.0;
    p.range_stddev = p.range_stddev_per_metre = 0.0;
    return p;
  }
  FaultSchedule none;
};

TEST_F(SonarTurretTest, ReceiversHearTheEchoByTheirOwnPath) {
  OccupancyGrid g = testing::room(10.0);
  testing::fillBox(g, 6.95, 5.30, 7.05, 5.40);  // a thin post ahead and to the left
  World world(g, SurfaceParameters{}, {});
  DiffDrive drive(robot, MotionParameters{}, {4.8, 5.0, 0.0}, 1);
  SonarTurret front(robot, 0, exact(), TurretParameters{}, 1);
  const auto r = front.fire({0.0, world, drive, none});
  ASSERT_TRUE(r);
  ASSERT_TRUE(r->echo[0] && r->echo[1] && r->echo[2]);
  // The turret sits at (5.0, 5.0); the post's nearest point is its corner (6.95, 5.30), the
  // reflecting point of every receiver's path.
  EXPECT_NEAR(r->ranges[1], std::hypot(1.95, 0.30), 1e-9);
  EXPECT_NEAR(r->ranges[0], (std::hypot(1.95, 0.30) + std::hypot(1.95, 0.24)) / 2, 1e-9);
  // The left receiver is nearer the post than the right one: triaural bearing.
  EXPECT_LT(r->ranges[0], r->ranges[1]);
  EXPECT_LT(r->ranges[1], r->ranges[2]);
  // Each range is half the path, so the receivers 0.12 m apart differ by 0.06 sin(bearing).
  EXPECT_NEAR(r->ranges[2] - r->ranges[0], 0.06 * std::sin(std::atan2(0.35, 1.95)), 0.004);
}

TEST_F(SonarTurretTest, AnObstacleInTheDeadZoneIsTooCloseAtEveryReceiver) {
  OccupancyGrid g = testing::room(10.0);
  testing::fillBox(g, 5.2, 4.5, 5.3, 5.5);  // 0.2 m ahead of the front turret
  World world(g, SurfaceParameters{}, {});
  DiffDrive drive(robot, MotionParameters{}, {4.8, 5.0, 0.0}, 1);
  SonarParameters p = exact();
  p.min_range = robot.turrets.min_range;
  p.spurious_probability = 0.3;
  SonarTurret front(robot, 0, p, TurretParameters{}, 1);
  for (int k = 0; k < 10; ++k) {
    const auto r = front.fire({0.6 * k, world, drive, none});
    ASSERT_TRUE(r);
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(r->echo[i]) << i;  // an echo at range 0: "too close", not "nothing"
      EXPECT_EQ(r->ranges[i], 0.0) << i;
    }
  }
}

TEST_F(SonarTurretTest, PointsWhereItIsToldAndTheRearOneLooksBack) {
  World world(testing::room(10.0), SurfaceParameters{}, {});
  DiffDrive drive(robot, MotionParameters{}, {3.0, 5.0, 0.0}, 1);
  SonarTurret front(robot, 0, exact(), TurretParameters{}, 1);
  SonarTurret rear(robot, 1, exact(), TurretParameters{}, 1);
  front.pointTo(M_PI / 2);
  front.advance(2.0);
  const auto left = front.fire({2.0, world, drive, none});
  ASSERT_TRUE(left && left->echo[1]);
  EXPECT_NEAR(left->angle, M_PI / 2, 1e-9);
  EXPECT_NEAR(left->ranges[1], 9.9 - 5.0, 0.05);  // north wall's face at 9.9
  const auto back = rear.fire({2.0, world, drive, none});
  ASSERT_TRUE(back && back->echo[1]);
  EXPECT_NEAR(back->ranges[1], 3.0 - 0.2 - 0.1, 0.05);  // west wall from x = 2.8
}

TEST_F(SonarTurretTest, FaultsPerReceiverAndPerTurret) {
  World world(testing::room(10.0), SurfaceParameters{}, {});
  DiffDrive drive(robot, MotionParameters{}, {5.0, 5.0, 0.0}, 1);
  SonarTurret front(robot, 0, exact(), TurretParameters{}, 1);
  const FaultSchedule faults({{"turret_front_rx_left", FaultType::kSilent, 0, 1},
                              {"turret_front_rx_right", FaultType::kBias, 0, 1, 0.25},
                              {"turrets", FaultType::kSilent, 5, 6}});
  const auto r = front.fire({0.5, world, drive, faults});
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->echo[0]);
  EXPECT_NEAR(r->ranges[2] - r->ranges[1], 0.25, 0.01);
  EXPECT_FALSE(front.fire({5.5, world, drive, faults}));
}

}  // namespace
}  // namespace robot_sim
