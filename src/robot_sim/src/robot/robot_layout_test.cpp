#include "robot_sim/robot/robot_layout.h"

#include <gtest/gtest.h>

#include "../testing/test_worlds.h"

namespace robot_sim {
namespace {

TEST(RobotLayout, MountsOfTheThesisRobot) {
  const RobotDescription r = loadRobotDescription(testing::robotDescriptionFile());
  const auto belt = beltMounts(r);
  ASSERT_EQ(belt.size(), 12u);
  EXPECT_EQ(belt[0].name, "belt_00");
  EXPECT_NEAR(belt[6].pose.yaw, M_PI, 1e-9);  // the rear transducer
  EXPECT_DOUBLE_EQ(belt[6].z, 0.40);
  const TurretMount rear = turretMount(r, 1);
  EXPECT_EQ(rear.name, "turret_rear");
  EXPECT_EQ(rear.receiver_names, (std::vector<std::string>{"rx_left", "rx_centre", "rx_right"}));
  EXPECT_NEAR(rear.pose.yaw, M_PI, 1e-12);
  EXPECT_THROW(turretMount(r, 2), std::out_of_range);
  const auto beacons = beaconReceiverMounts(r);
  ASSERT_EQ(beacons.size(), 2u);
  EXPECT_DOUBLE_EQ(beacons[0].z, 1.75);
  EXPECT_DOUBLE_EQ(compassMount(r).z, 1.20);
}

TEST(RobotLayout, FootprintCornersFollowThePose) {
  const RobotDescription r = loadRobotDescription(testing::robotDescriptionFile());
  const auto corners = footprintCorners(r, {1.0, 2.0, M_PI / 2});
  ASSERT_EQ(corners.size(), 4u);
  // Front-left corner (0.325, 0.325) turned a quarter left: (-0.325, 0.325) from (1, 2).
  EXPECT_NEAR(corners[0].x(), 1.0 - 0.325, 1e-12);
  EXPECT_NEAR(corners[0].y(), 2.0 + 0.325, 1e-12);
}

}  // namespace
}  // namespace robot_sim
