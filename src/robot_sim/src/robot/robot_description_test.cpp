#include "robot_sim/robot/robot_description.h"

#include <gtest/gtest.h>

#include <fstream>

#include "../testing/test_worlds.h"

namespace robot_sim {
namespace {

TEST(RobotDescription, ReadsTheThesisRobot) {
  const RobotDescription r = loadRobotDescription(testing::robotDescriptionFile());
  EXPECT_DOUBLE_EQ(r.length, 0.65);
  EXPECT_DOUBLE_EQ(r.width, 0.65);
  EXPECT_GT(r.wheel_radius, 0.0);
  EXPECT_GT(r.track, 0.0);
  EXPECT_DOUBLE_EQ(r.max_speed, 1.0);
  EXPECT_EQ(r.counts_per_revolution, 2000);
  EXPECT_EQ(r.counter_bits, 16);
  EXPECT_DOUBLE_EQ(r.compass_time_constant, 4.0);
  EXPECT_DOUBLE_EQ(r.compass_rate, 1.0);
  ASSERT_EQ(r.belt.size(), 12u);
  EXPECT_EQ(r.belt[0].name, "belt_00");
  EXPECT_NEAR(r.belt[6].pose.yaw, M_PI, 1e-9);  // the rear transducer
  ASSERT_EQ(r.turrets.size(), 2u);
  EXPECT_EQ(r.turrets[1].name, "turret_rear");
  EXPECT_EQ(r.turrets[0].receiver_names[1], "rx_centre");
  EXPECT_NEAR(r.turret_step, M_PI / 60, 1e-12);
  ASSERT_EQ(r.beacon_receivers.size(), 2u);
  EXPECT_DOUBLE_EQ(r.beacon_receivers[0].z, 1.75);
  EXPECT_NEAR(1.0 / r.beacon_rate, 1.5, 1e-3);  // Table 6-2
  EXPECT_NEAR(1.0 / r.turret_rate, 0.6, 1e-3);
}

TEST(RobotDescription, NamesTheBadKey) {
  const std::string path = "/tmp/robot_sim_bad_robot.yaml";
  std::ifstream in(testing::robotDescriptionFile());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("radius: 0.10"), 12, "radius: -1.0");
  std::ofstream(path) << text;
  try {
    loadRobotDescription(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace robot_sim
