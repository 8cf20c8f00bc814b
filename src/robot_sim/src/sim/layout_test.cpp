// The simulator builds the robot from its description alone: a second layout (config/robots/
// ring8.yaml: 8 belt transducers, no turrets, beacon receivers or cameras) runs with the
// shipped sim.yaml and gives the readings that layout has, and only those.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "../testing/test_worlds.h"
#include "robot_sim/sim/simulator.h"

namespace robot_sim {
namespace {

namespace emu = robot_driver::emulation;

struct Readings : emu::ReadingSink {
  std::vector<emu::SonarReading> sonar;
  std::vector<emu::CompassReading> compass;
  std::size_t wheels = 0, turrets = 0, beacons = 0;
  void onWheels(const emu::WheelReading&) override { ++wheels; }
  void onCompass(const emu::CompassReading& r) override { compass.push_back(r); }
  void onSonar(const emu::SonarReading& r) override { sonar.push_back(r); }
  void onTurret(const emu::TurretReading&) override { ++turrets; }
  void onBeacon(const emu::BeaconReading&) override { ++beacons; }
};

RobotDescription ring8() {
  return loadRobotDescription(testing::sourceDir() + "/config/robots/ring8.yaml");
}

Readings run(const RobotDescription& robot, const SimConfig& config, double seconds) {
  WorldDescription world = testing::roomWorld(10.0);
  world.start = {3.0, 5.0, 0.0};
  Simulator sim(robot, config, world);
  Readings r;
  sim.setReadingSink(&r);
  sim.advanceTo(seconds);
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? -1.0 : v[v.size() / 2];
}

TEST(Ring8Layout, EightBeltReadingsAndNoTurretOrBeaconReadings) {
  const RobotDescription robot = ring8();
  SimConfig config = loadSimConfig(testing::sourceDir() + "/config/sim.yaml", robot);
  config.route_enabled = false;
  EXPECT_TRUE(config.cameras.empty());  // sim.yaml's camera models, but ring8 has no cameras
  const Readings r = run(robot, config, 10.0);

  EXPECT_EQ(r.turrets, 0u);
  EXPECT_EQ(r.beacons, 0u);
  EXPECT_EQ(r.wheels, 200u);  // 20 Hz from 0.025 s
  // Two full rings a second (ring8's rate), every transducer index 0-7 and no other.
  std::map<int, std::vector<double>> ranges;
  for (const auto& s : r.sonar) {
    ASSERT_LT(s.transducer, 8);
    if (s.echo) ranges[s.transducer].push_back(s.range);
  }
  EXPECT_NEAR(static_cast<double>(r.sonar.size()), 10 * 2 * 8, 8);
  std::map<int, std::size_t> fired;
  for (const auto& s : r.sonar) ++fired[s.transducer];
  EXPECT_EQ(fired.size(), 8u);
  // From (3, 5) facing +x in a 10 m room with 0.1 m walls, the transducers on the 0.25 m ring
  // that face a wall squarely: ring_4 (back, 2.75 - 0.1), ring_2 and ring_6 (sides, 4.9 - 0.25).
  EXPECT_NEAR(median(ranges[4]), 2.65, 0.1);
  EXPECT_NEAR(median(ranges[2]), 4.65, 0.1);
  EXPECT_NEAR(median(ranges[6]), 4.65, 0.1);
}

TEST(Ring8Layout, TheCompassReadsTheHeadingOfItsMountedAxis) {
  // ring8 mounts the compass turned 90 degrees left: it reads the robot's heading minus 90
  // (headings run clockwise).
  const RobotDescription turned = ring8();
  RobotDescription straight = turned;
  straight.compass.yaw = 0.0;
  SimConfig config = defaultSimConfig(turned);
  config.route_enabled = false;
  const Readings a = run(turned, config, 5.0), b = run(straight, config, 5.0);
  ASSERT_FALSE(a.compass.empty());
  ASSERT_EQ(a.compass.size(), b.compass.size());
  const double difference = std::remainder(
      a.compass.back().magnetic_heading_deg - b.compass.back().magnetic_heading_deg, 360.0);
  EXPECT_NEAR(difference, -90.0, 5.0);
}

}  // namespace
}  // namespace robot_sim
