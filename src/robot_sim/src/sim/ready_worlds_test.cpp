// Each ready world's scripted mission runs to its end without touching anything, and shows
// what the world was built for.
#include <gtest/gtest.h>

#include "../testing/test_worlds.h"
#include "robot_sim/sim/simulator.h"

namespace robot_sim {
namespace {

namespace emu = robot_driver::emulation;

struct Counter : emu::ReadingSink {
  void onWheels(const emu::WheelReading&) override {}
  void onCompass(const emu::CompassReading&) override {}
  void onSonar(const emu::SonarReading& r) override { sonar_echoes += r.echo; }
  void onTurret(const emu::TurretReading&) override {}
  void onBeacon(const emu::BeaconReading& r) override { (r.valid ? valid : invalid)[r.emitter]++; }
  int sonar_echoes = 0;
  int valid[2] = {0, 0}, invalid[2] = {0, 0};
};

struct Case {
  std::string world;
  double duration;
};

class ReadyWorldMission : public ::testing::TestWithParam<Case> {};

TEST_P(ReadyWorldMission, RunsItsRouteWithoutCollisions) {
  const RobotDescription robot = loadRobotDescription(testing::robotDescriptionFile());
  SimConfig config = loadSimConfig(testing::sourceDir() + "/config/sim.yaml", robot);
  config.cameras.clear();
  Simulator sim(robot, config, loadWorld(testing::sourceDir() + "/worlds/" + GetParam().world));
  Counter counter;
  sim.setReadingSink(&counter);
  double t = 0;
  while (sim.routeActive() && t < GetParam().duration) sim.advanceTo(t += 1.0);
  EXPECT_FALSE(sim.routeActive()) << "route not finished after " << t << " s";
  RecordProperty("mission_seconds", static_cast<int>(t));
  std::printf("%s: mission of %.0f s\n", GetParam().world.c_str(), t);
  EXPECT_EQ(sim.drive().collisions(), 0u);
  EXPECT_GT(counter.sonar_echoes, 100);
  if (GetParam().world == "lab") {
    // Fig. 6-11: an obstacle hides an emitter for part of the run.
    EXPECT_GT(counter.invalid[0] + counter.invalid[1], 0);
    EXPECT_GT(counter.valid[0], 0);
    EXPECT_GT(counter.valid[1], 0);
  }
  if (GetParam().world == "corridor") {
    EXPECT_GT(counter.invalid[1], 0);  // the far end is out of range from the start
  }
}

INSTANTIATE_TEST_SUITE_P(Worlds, ReadyWorldMission,
                         ::testing::Values(Case{"lab", 120}, Case{"corridor", 150},
                                           Case{"hall", 150}),
                         [](const auto& info) { return info.param.world; });

}  // namespace
}  // namespace robot_sim
