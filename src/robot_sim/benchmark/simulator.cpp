// How fast the simulator runs: a minute of the lab mission (with and without the cameras),
// and its costliest models, the sonar cone walk and the camera rendering. The real-time
// factor a run can reach is about 60 s divided by the minute's time (the node and the
// driver take their share on top).
// Run: devel/lib/robot_sim/robot_sim_bench_simulator, or scripts/bench.sh simulator.
#include <benchmark/benchmark.h>

#include "robot_sim/sim/simulator.h"

namespace robot_sim {
namespace {

namespace emu = robot_driver::emulation;

struct NullSink : emu::ReadingSink {
  void onWheels(const emu::WheelReading&) override {}
  void onCompass(const emu::CompassReading&) override {}
  void onSonar(const emu::SonarReading&) override {}
  void onTurret(const emu::TurretReading&) override {}
  void onBeacon(const emu::BeaconReading&) override {}
};

const RobotDescription& robot() {
  static const RobotDescription r = loadRobotDescription(ROBOT_DESCRIPTION_FILE);
  return r;
}
const WorldDescription& lab() {
  static const WorldDescription w = loadWorld(std::string(ROBOT_SIM_SOURCE_DIR) + "/worlds/lab");
  return w;
}
SimConfig config(bool cameras) {
  SimConfig c = loadSimConfig(std::string(ROBOT_SIM_SOURCE_DIR) + "/config/sim.yaml", robot());
  if (!cameras) c.cameras.clear();
  return c;
}

void simulateMinute(benchmark::State& state, bool cameras) {
  for (auto _ : state) {
    Simulator sim(robot(), config(cameras), lab());
    NullSink sink;
    sim.setReadingSink(&sink);
    for (int i = 1; i <= 6000; ++i) sim.advanceTo(i * 0.01);  // the node's clock steps
    benchmark::DoNotOptimize(sim.drive().pose());
  }
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(60.0 * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_LabMinute(benchmark::State& state) { simulateMinute(state, false); }
void BM_LabMinuteWithCameras(benchmark::State& state) { simulateMinute(state, true); }
BENCHMARK(BM_LabMinute)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LabMinuteWithCameras)->Unit(benchmark::kMillisecond);

void BM_SonarCone(benchmark::State& state) {
  World world(lab().truth, SurfaceParameters{}, {});
  SonarParameters p;
  p.half_angle = robot().sonar_belt.field_of_view / 2;
  double yaw = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(traceEcho(world, {6.0, 2.0, yaw}, p));
    yaw += 0.1;
  }
}
BENCHMARK(BM_SonarCone)->Unit(benchmark::kMicrosecond);

void BM_CameraFrame(benchmark::State& state) {
  World world(lab().truth, SurfaceParameters{}, {});
  CameraParameters p;
  RandomStream random(1, "camera");
  CameraFrame frame;
  for (auto _ : state) {
    renderCamera(world, {1.2, 1.6, 0.3}, p, random, frame);
    benchmark::DoNotOptimize(frame.rgb.data());
  }
}
BENCHMARK(BM_CameraFrame)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace robot_sim

BENCHMARK_MAIN();
