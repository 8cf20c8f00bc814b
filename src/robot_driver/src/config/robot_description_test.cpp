#include "robot_driver/config/robot_description.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "robot_driver/config/beacon_map.h"

namespace robot_driver {
namespace config {
namespace {

std::string packageFile(const std::string& relative) {
  return std::string(ROBOT_DRIVER_SOURCE_DIR) + "/" + relative;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RobotDescription, LoadsThePackagesRobotYaml) {
  const RobotDescription d = loadRobotDescription(packageFile("config/robot.yaml"));
  EXPECT_EQ(d.base_frame, "base_link");
  EXPECT_DOUBLE_EQ(d.wheels.radius, 0.10);
  EXPECT_DOUBLE_EQ(d.wheels.track, 0.50);
  EXPECT_EQ(d.encoders.counts_per_revolution, 2000);
  EXPECT_NEAR(d.countsPerMetre(), 2000.0 / (2 * M_PI * 0.1), 1e-9);
  ASSERT_EQ(d.sonar_belt.transducers.size(), 12u);
  EXPECT_NEAR(d.sonar_belt.transducers[6].yaw, M_PI, 1e-12);
  EXPECT_EQ(d.beltFrame(3), "sonar_belt_03");
  ASSERT_EQ(d.turrets.units.size(), 2u);
  EXPECT_EQ(d.turretFrame(1), "turret_rear_link");
  EXPECT_EQ(d.receiverFrame(0, 2), "turret_front_rx_right");
  EXPECT_NEAR(d.turrets.units[1].zero_yaw, M_PI, 1e-12);
  EXPECT_EQ(d.beacon_receivers.units[1].name, "beacon_rx_right");
  EXPECT_EQ(d.compass.frame, "compass_link");
  EXPECT_DOUBLE_EQ(d.compass.yaw, 0.0);
  EXPECT_DOUBLE_EQ(d.footprint.length, 0.65);
  EXPECT_DOUBLE_EQ(d.dynamos.rate, 20.0);
  ASSERT_EQ(d.cameras.size(), 2u);
  EXPECT_EQ(d.cameraOpticalFrame(1), "camera_right_optical_frame");
  // compass, 12 belt, 2 x 3 turret receivers, 2 beacon receivers, 2 cameras
  EXPECT_EQ(d.sensorFrames().size(), 1u + 12u + 6u + 2u + 2u);
  EXPECT_EQ(d.beltTopics().size(), 12u);
  EXPECT_EQ(d.beltTopic(3), "sonar/belt_03");
  ASSERT_EQ(d.turretTopics().size(), 6u);
  EXPECT_EQ(d.turretTopics()[5], "sonar/turret_rear/rx_right");
}

TEST(RobotDescription, TheFramePrefixNamesEveryFrameAndJoint) {
  RobotDescription d = loadRobotDescription(packageFile("config/robot.yaml"));
  d.frame_prefix = "robot2/";
  EXPECT_EQ(d.baseFrame(), "robot2/base_link");
  EXPECT_EQ(d.turretJoint(0), "robot2/turret_front_joint");
  EXPECT_EQ(d.leftWheelJoint(), "robot2/left_wheel_joint");
  for (const auto& f : d.sensorFrames()) EXPECT_EQ(f.rfind("robot2/", 0), 0u) << f;
}

TEST(RobotDescription, AnyNumberOfSensorsIncludingNone) {
  // The simulator's second layout: 8 transducers, no turrets, beacon receivers or cameras.
  const RobotDescription d =
      loadRobotDescription(packageFile("../robot_sim/config/robots/ring8.yaml"));
  ASSERT_EQ(d.sonar_belt.transducers.size(), 8u);
  EXPECT_EQ(d.beltFrame(7), "sonar_ring_7");
  EXPECT_NEAR(d.sonar_belt.transducers[3].yaw, 3 * M_PI / 4, 1e-12);
  EXPECT_TRUE(d.turrets.units.empty());
  EXPECT_TRUE(d.beacon_receivers.units.empty());
  EXPECT_TRUE(d.cameras.empty());
  EXPECT_NEAR(d.compass.yaw, M_PI / 2, 1e-12);
  EXPECT_EQ(d.sensorFrames().size(), 1u + 8u);
  EXPECT_THROW(d.turretFrame(0), std::out_of_range);
}

// Replaces the first occurrence of `from` in the package's robot.yaml.
std::string editedRobotYaml(const std::string& from, const std::string& to) {
  std::string text = readFile(packageFile("config/robot.yaml"));
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

void expectError(const std::string& yaml, const std::string& fragment) {
  try {
    parseRobotDescription(yaml);
    ADD_FAILURE() << "accepted, expected an error about " << fragment;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(RobotDescription, ErrorsNameTheKey) {
  expectError(editedRobotYaml("radius: 0.10", "radius: -0.10"), "wheels.radius");
  expectError(editedRobotYaml("counter_bits: 16", "counter_bits: 12"), "encoders.counter_bits");
  expectError(editedRobotYaml("{name: belt_11,", "{name: belt_10,"),
              "sonar_belt.transducers[11].name repeats the frame or joint name 'sonar_belt_10'");
  expectError(editedRobotYaml("{name: beacon_rx_right,", "{name: compass_link,"),
              "beacon_receivers.units[1].name repeats");
  expectError(editedRobotYaml("        - {name: rx_right, offset: -0.06}\n",
                              "        - {name: rx_right, offset: -0.06}\n"
                              "        - {name: a, offset: 0}\n        - {name: b, offset: 0}\n"
                              "        - {name: c, offset: 0}\n        - {name: d, offset: 0}\n"
                              "        - {name: e, offset: 0}\n        - {name: f, offset: 0}\n"),
              "turrets.units[0].receivers must list 1 to 8 entries");
  expectError(editedRobotYaml("  yaw_deg: 0.0          # mounting yaw", "  yaw: 0.0 #"),
              "compass.yaw_deg is missing");
  expectError(editedRobotYaml("  mass: 60.0", "  mass: 0"), "footprint.mass");
  expectError(editedRobotYaml("track: 0.50", "track: wide"), "wheels.track");
  expectError(editedRobotYaml("left_direction: 1", "left_direction: 2"), "left_direction");
  expectError(editedRobotYaml("  min_range: 0.30       # m, dead zone", "  min_range: 6.0 #"),
              "min_range");
  expectError("wheels: [", "not valid YAML");
  EXPECT_THROW(loadRobotDescription("/nonexistent/robot.yaml"), std::runtime_error);
}

TEST(BeaconMap, LoadsTheExampleAndRejectsBadMaps) {
  const BeaconMap m = loadBeaconMap(packageFile("config/beacons.yaml"));
  EXPECT_EQ(m.frame, "map");
  ASSERT_EQ(m.emitters.size(), 2u);
  EXPECT_EQ(m.emitters[1].name, "emitter_1");
  EXPECT_DOUBLE_EQ(m.emitters[1].x, 9.5);
  EXPECT_THROW(parseBeaconMap("frame: map\nemitters: []\n"), std::runtime_error);
  EXPECT_THROW(parseBeaconMap("emitters:\n  - {name: a, x: 0, y: 0, z: 0}\n"
                              "  - {name: a, x: 1, y: 0, z: 0}\n"),
               std::runtime_error);
  EXPECT_THROW(parseBeaconMap("emitters:\n  - {name: a, x: .nan, y: 0, z: 0}\n"),
               std::runtime_error);
  EXPECT_THROW(parseBeaconMap("emitters:\n  - {name: a, y: 0, z: 0}\n"), std::runtime_error);
}

}  // namespace
}  // namespace config
}  // namespace robot_driver
