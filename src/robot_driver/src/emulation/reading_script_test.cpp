#include "robot_driver/emulation/reading_script.h"

#include <gtest/gtest.h>

#include <cmath>

namespace robot_driver {
namespace emulation {
namespace {

struct Counter : ReadingSink {
  std::vector<WheelReading> wheels;
  std::vector<CompassReading> compass;
  std::vector<SonarReading> sonar;
  std::vector<TurretReading> turret;
  std::vector<BeaconReading> beacon;
  void onWheels(const WheelReading& r) override { wheels.push_back(r); }
  void onCompass(const CompassReading& r) override { compass.push_back(r); }
  void onSonar(const SonarReading& r) override { sonar.push_back(r); }
  void onTurret(const TurretReading& r) override { turret.push_back(r); }
  void onBeacon(const BeaconReading& r) override { beacon.push_back(r); }
};

TEST(ReadingScript, ParsesEveryDevice) {
  const auto entries = parseReadingScript(
      "# a comment\n"
      "0.00 wheels 65535 2 0.25 -0.25\n"
      "\n"
      "1.00 compass 359.5   # trailing comment\n"
      "1.00 sonar 11 none\n"
      "1.00 sonar 3 1.25\n"
      "1.20 turret 1 0.5236 1.0 none 1.2\n"
      "1.50 beacon 0 1 7.05\n");
  ASSERT_EQ(entries.size(), 6u);
  Counter c;
  for (const auto& e : entries) deliver(e, 100.0, c);
  ASSERT_EQ(c.wheels.size(), 1u);
  EXPECT_EQ(c.wheels[0].left_count, 65535);
  EXPECT_DOUBLE_EQ(c.wheels[0].right_speed, -0.25);
  EXPECT_DOUBLE_EQ(c.wheels[0].stamp, 100.0);
  EXPECT_DOUBLE_EQ(c.compass[0].magnetic_heading_deg, 359.5);
  EXPECT_DOUBLE_EQ(c.compass[0].stamp, 101.0);
  ASSERT_EQ(c.sonar.size(), 2u);
  EXPECT_FALSE(c.sonar[0].echo);
  EXPECT_TRUE(c.sonar[1].echo);
  EXPECT_EQ(c.turret[0].echo, (std::vector<bool>{true, false, true}));
  EXPECT_DOUBLE_EQ(c.beacon[0].range, 7.05);
  EXPECT_EQ(c.beacon[0].emitter, 1);
}

void expectError(const std::string& text, const std::string& fragment) {
  try {
    parseReadingScript(text);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(ReadingScript, ErrorsNameTheLine) {
  expectError("0 wheels 1 2 3\n", "line 1: missing right_speed");
  expectError("0 compass 1\n0 sonar 256 1.0\n", "line 2: transducer");
  expectError("0 turret 0 0.5\n", "line 1: missing range");
  expectError("1 compass 1\n0 compass 2\n", "time goes backwards");
  expectError("0 lidar 1\n", "unknown device");
  expectError("0 compass north\n", "not a number");
  expectError("0 compass 1 2\n", "unexpected '2'");
  expectError("0 beacon 0 0 -1\n", "non-negative");
}

TEST(ReadingScript, DemoIsAConsistentCircle) {
  const auto robot =
      config::loadRobotDescription(std::string(ROBOT_DRIVER_SOURCE_DIR) + "/config/robot.yaml");
  const auto entries = demoScript(robot, 10.0);
  Counter c;
  for (const auto& e : entries) deliver(e, 0.0, c);
  EXPECT_EQ(c.wheels.size(), 201u);
  EXPECT_EQ(c.compass.size(), 11u);
  EXPECT_EQ(c.sonar.size(), 11u * 12u);
  EXPECT_EQ(c.beacon.size(), 4u * 7u);
  ASSERT_EQ(c.turret.size(), 2u * 17u);
  EXPECT_EQ(c.turret[0].ranges.size(), 3u);
  // The right wheel (outside of a left turn) runs faster than the left.
  EXPECT_GT(c.wheels.back().right_speed, c.wheels.back().left_speed);
  // Heading decreases (clockwise from north) as the robot turns left.
  EXPECT_LT(c.compass[5].magnetic_heading_deg, c.compass[0].magnetic_heading_deg);
}

TEST(ReadingScript, DemoReadsWhatTheDescriptionLists) {
  const auto robot = config::loadRobotDescription(std::string(ROBOT_DRIVER_SOURCE_DIR) +
                                                  "/../robot_sim/config/robots/ring8.yaml");
  Counter c;
  for (const auto& e : demoScript(robot, 10.0)) deliver(e, 0.0, c);
  EXPECT_EQ(c.sonar.size(), 11u * 8u);
  EXPECT_TRUE(c.turret.empty());
  EXPECT_TRUE(c.beacon.empty());
}

TEST(ReadingScript, TurretLinesHaveOneRangePerReceiver) {
  const auto entries = parseReadingScript("0.6 turret 3 0.5 1.0 none\n");
  ASSERT_EQ(entries.size(), 1u);
  const auto& t = std::get<TurretReading>(entries[0].reading);
  EXPECT_EQ(t.turret, 3);
  EXPECT_EQ(t.echo, (std::vector<bool>{true, false}));
  EXPECT_DOUBLE_EQ(t.ranges[0], 1.0);
}

}  // namespace
}  // namespace emulation
}  // namespace robot_driver
