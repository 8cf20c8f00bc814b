#include "robot_sim/sim/sim_config.h"

#include <gtest/gtest.h>

#include <fstream>

#include "../testing/test_worlds.h"

namespace robot_sim {
namespace {

class SimConfigTest : public ::testing::Test {
 protected:
  RobotDescription robot = loadRobotDescription(testing::robotDescriptionFile());
  std::string shipped = testing::sourceDir() + "/config/sim.yaml";
};

TEST_F(SimConfigTest, TheShippedFileHasTheThesisFigures) {
  const SimConfig c = loadSimConfig(shipped, robot);
  EXPECT_DOUBLE_EQ(c.compass.time_constant, 4.0);     // eq. 3.81, from robot.yaml
  EXPECT_DOUBLE_EQ(c.compass.noise_stddev_deg, 1.0);  // App. D / Table 6-1
  EXPECT_DOUBLE_EQ(c.beacons.range_stddev, 0.02);     // Table 6-1, robot.yaml
  EXPECT_DOUBLE_EQ(c.belt.min_range, 0.30);           // App. C dead zone
  EXPECT_DOUBLE_EQ(c.belt.max_range, 5.0);
  EXPECT_NEAR(c.belt.half_angle, robot.sonar_belt.field_of_view / 2, 1e-12);
  ASSERT_EQ(c.compass.deviation.points().size(), 4u);  // config/compass.yaml, the driver's too
  EXPECT_DOUBLE_EQ(c.compass.deviation.deviation(90.0), 2.0);
  EXPECT_EQ(c.cameras.size(), 2u);
  EXPECT_NEAR(c.cameras[0].field_of_view, M_PI / 4, 1e-12);  // 4.7.3
  EXPECT_TRUE(c.route_enabled);
  EXPECT_EQ(c.links.size(), 7u);
  // Odometry's systematic error is on: radius 0.5-1 %, track 1-2 % off robot.yaml's.
  EXPECT_GE(std::abs(c.motion.radius_scale_left - 1.0), 0.005);
  EXPECT_LE(std::abs(c.motion.radius_scale_left - 1.0), 0.01);
  EXPECT_GE(std::abs(c.motion.radius_scale_right - 1.0), 0.005);
  EXPECT_LE(std::abs(c.motion.radius_scale_right - 1.0), 0.01);
  EXPECT_GE(std::abs(c.motion.track_scale - 1.0), 0.01);
  EXPECT_LE(std::abs(c.motion.track_scale - 1.0), 0.02);
  EXPECT_GT(c.motion.blocked_wheel_spin, 0.0);
  // The sonar's amplitude model, the same for the belt and the turrets.
  EXPECT_DOUBLE_EQ(c.belt.beam_edge_loss_db, 20.0);
  EXPECT_DOUBLE_EQ(c.turret.amplitude_fluctuation_db, 3.0);
  // The generic robot's sensors are off, their mounts rotated (upside down, turned left).
  EXPECT_FALSE(c.imu.enabled);
  EXPECT_FALSE(c.gnss.enabled);
  EXPECT_DOUBLE_EQ(c.imu.rate, 100.0);
  EXPECT_NEAR(c.imu.roll, M_PI, 1e-12);
  EXPECT_NEAR(c.imu.yaw, M_PI / 2, 1e-12);
  EXPECT_NEAR(c.imu.gyro_bias.z(), 0.05 * M_PI / 180, 1e-12);
  EXPECT_NEAR(c.imu.yaw_drift_rate, ImuParameters().yaw_drift_rate, 1e-8);  // same default
  EXPECT_EQ(c.imu.frame, "imu_link");
  EXPECT_DOUBLE_EQ(c.gnss.rate, 5.0);
  EXPECT_EQ(c.gnss.frame, "gps_link");
  EXPECT_DOUBLE_EQ(c.gnss.datum.latitude, 40.4509);
  EXPECT_DOUBLE_EQ(c.gnss.position.z(), 0.6);
}

TEST_F(SimConfigTest, DefaultsComeFromTheRobot) {
  const SimConfig c = defaultSimConfig(robot);
  EXPECT_DOUBLE_EQ(c.turret.max_range, robot.turrets.max_range);
  EXPECT_TRUE(c.cameras.empty());
}

TEST_F(SimConfigTest, RejectsMisspeltKeysAndBadValues) {
  const std::string path = "/tmp/robot_sim_config_test.yaml";
  auto expectError = [&](const std::string& text, const std::string& fragment) {
    std::ofstream(path) << text;
    try {
      loadSimConfig(path, robot);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectError("compass: {noise_stdev_deg: 1.0}\n", "noise_stdev_deg");
  expectError("sonar: {miss_probability: 1.5}\n", "miss_probability");
  expectError("physics_step: .nan\n", "physics_step");
  expectError("sonar: {pattern: spiral}\n", "pattern");
  expectError("imu: {rate: -100}\n", "rate");
  expectError("imu: {gyro_noise_density_deg: .nan}\n", "gyro_noise_density_deg");
  expectError("imu: {position: [0, 1]}\n", "position");
  expectError("imu: {gyro_bias_deg: [0, .inf, 0]}\n", "gyro_bias_deg");
  expectError("imu: {frame: ''}\n", "frame");
  expectError("imu: {enabled: maybe}\n", "enabled");
  expectError("gnss: {horizontal_stddev: -1}\n", "horizontal_stddev");
  expectError("gnss: {datum: {latitude: 95}}\n", "latitude");
  expectError("gnss: {datum: {lat: 40}}\n", "lat");
  expectError("gnss: {rate: 0}\n", "rate");
  std::ofstream("/tmp/robot_sim_bad_compass.yaml") << "deviation_table: [[0, 50]]\n";
  expectError("compass: {calibration_file: /tmp/robot_sim_bad_compass.yaml}\n", "deviation_table");
  std::remove("/tmp/robot_sim_bad_compass.yaml");
  std::remove(path.c_str());
}

}  // namespace
}  // namespace robot_sim
