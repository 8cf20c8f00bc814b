// The offline tool's throughput (issue: >= 200,000 sensor messages per second on one core):
// the generic robot's three nodes (config/generic_robot_nodes.yaml) over a synthetic bag of
// 700 s, about 108,500 messages (odometry 50 Hz, IMU 100 Hz, GNSS 5 Hz), read, fused and
// written to a bag and a CSV (argument 1) or not written (0). Baseline in the same run: reading the
// bag and deserialising every message without fusing (rosbag's own cost).
#include <benchmark/benchmark.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "../src/offline/state_offline.h"
#include "../src/offline/synthetic_bag.h"

namespace {

const std::string kConfig = std::string(FUSION_NODES_SOURCE_DIR) + "/config/";

const std::string& syntheticBag() {
  static const std::string path = [] {
    ros::Time::init();
    fusion_nodes::SyntheticBagSpec spec;
    spec.duration = 700.0;
    spec.gnss_rate = 5.0;
    const std::string p =
        "/tmp/fusion_nodes_bench_state_offline_" + std::to_string(getpid()) + ".bag";
    fusion_nodes::writeSyntheticBag(p, spec, fusion_nodes::SyntheticTrajectory(spec));
    std::atexit([] { std::remove(syntheticBag().c_str()); });
    return p;
  }();
  return path;
}

void BM_OfflineFusion(benchmark::State& state) {
  fusion_nodes::OfflineOptions o;
  o.config = kConfig + "generic_robot_nodes.yaml";
  o.filter_config = kConfig + "state_filter.yaml";
  o.selector_config = kConfig + "best_estimate_selector.yaml";
  o.input = syntheticBag();
  if (state.range(0) == 1) {
    o.output_bag = o.input + ".out.bag";
    o.output_csv = o.input + ".out.csv";
  }
  std::uint64_t messages = 0;
  double bag_seconds = 0.0;
  for (auto _ : state) {
    const auto s = fusion_nodes::runOfflineFusion(o);
    messages += s.messages;
    bag_seconds += s.bag_seconds;
  }
  if (!o.output_bag.empty()) std::remove(o.output_bag.c_str());
  if (!o.output_csv.empty()) std::remove(o.output_csv.c_str());
  state.SetItemsProcessed(static_cast<int64_t>(messages));
  state.counters["messages_per_s"] =
      benchmark::Counter(static_cast<double>(messages), benchmark::Counter::kIsRate);
  state.counters["x_real_time"] = benchmark::Counter(bag_seconds, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OfflineFusion)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Baseline: rosbag::View over the same bag, every message deserialised, nothing fused.
void BM_ReadBagOnly(benchmark::State& state) {
  std::uint64_t messages = 0;
  for (auto _ : state) {
    rosbag::Bag bag(syntheticBag());
    rosbag::View view(bag);
    for (const rosbag::MessageInstance& m : view) {
      if (m.getTopic() == "/odometry/wheel") {
        benchmark::DoNotOptimize(m.instantiate<nav_msgs::Odometry>());
      } else {
        std::vector<std::uint8_t> buffer(m.size());
        ros::serialization::OStream out(buffer.data(), static_cast<std::uint32_t>(buffer.size()));
        m.write(out);
        benchmark::DoNotOptimize(buffer.data());
      }
      ++messages;
    }
  }
  state.SetItemsProcessed(static_cast<int64_t>(messages));
  state.counters["messages_per_s"] =
      benchmark::Counter(static_cast<double>(messages), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReadBagOnly)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
