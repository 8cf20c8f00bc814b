// Cost of the state fusion's update path (thesis chapter 3) on one core:
//   local update     prediction + internal validation + update + contribution, per node type
//   assimilation     external validation + assimilation of two peers' contributions
//   full cycle       3 nodes: observe, exchange, validate and assimilate
// Targets: issue 3, local update <= 2 us median, full cycle <= 20 us, no heap allocation;
// issue 11, every local update >= 3x faster than the baseline in the same run. The baseline
// is a 6-state EKF step written with dynamic-size Eigen matrices (MatrixXd), which allocates.
// The operator new and malloc of this binary count allocations: every benchmark reports
// allocs_per_iter, and fails if the update path allocates. After the runs the binary prints
// each benchmark's CPU time and its speed-up over the baseline (machines are noisy; the
// ratio within one run is the figure to compare).
//
//   fusion_core_bench_state_fusion --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include "fusion_core/experiments/thesis_nodes.h"
#include "fusion_core/state/local_filter_node.h"
#include "fusion_core/state/node_factory.h"

#include <benchmark/benchmark.h>

#include <Eigen/Dense>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <new>
#include <string>
#include <vector>

#include "allocation_counter.h"

namespace fs = fusion_core::state;

namespace {

fs::StateFusionConfig config(fs::ModelVariant variant) {
  fs::StateFusionConfig c = fs::StateFusionConfig::thesisDefaults();
  c.variant = variant;
  return c;
}

fs::MeasurementVector reading(int sensor, double t) {
  fs::MeasurementVector z;
  if (sensor == fs::kCompassSensor) {
    z = fs::MeasurementVector::Constant(1, 0.1);
  } else {
    z.resize(3);
    z << 0.5 * t, 0.01, 0.1;
  }
  return z;
}

// Reports allocations per iteration and fails the benchmark if the timed loop allocated.
class AllocationCheck {
 public:
  explicit AllocationCheck(benchmark::State& state) : state_(state), start_(g_allocations.load()) {}
  // Call right after the timed loop.
  void finish() {
    const double per_iter =
        static_cast<double>(g_allocations.load() - start_) /
        static_cast<double>(std::max<benchmark::IterationCount>(1, state_.iterations()));
    state_.counters["allocs_per_iter"] = per_iter;
    if (per_iter > 0.0 && !allowed_) state_.SkipWithError("the update path allocated");
  }
  void allow() { allowed_ = true; }
  ~AllocationCheck() = default;

 private:
  benchmark::State& state_;
  std::size_t start_;
  bool allowed_ = false;
};

template <int K>
std::unique_ptr<fs::FusionNode<K>> makeNode(fs::ModelVariant variant, int sensor) {
  if constexpr (K == 6) {
    return fs::makeSharedModelNode(config(variant), sensor);
  } else {
    return fs::makePerSensorNode(config(variant), sensor);
  }
}

template <int K>
void BM_LocalUpdate(benchmark::State& state) {
  const int sensor = static_cast<int>(state.range(0));
  auto node =
      makeNode<K>(K == 6 ? fs::ModelVariant::kShared : fs::ModelVariant::kPerSensor, sensor);
  node->reset(0.0);
  node->addControl(0.0, {0.5, 0.0});
  fs::SensorReading r;
  r.z = reading(sensor, 0.0);
  fs::Contribution<K> c;
  double t = 0.0;
  for (int i = 0; i < 10; ++i) {  // warm up past the P = 1000 I start
    t += 0.1;
    r.stamp = t;
    r.z = reading(sensor, t);
    node->observe(r, &c);
  }
  AllocationCheck check(state);
  for (auto _ : state) {
    t += 0.1;
    r.stamp = t;
    r.z(0) = sensor == fs::kCompassSensor ? 0.1 : 0.5 * t;
    benchmark::DoNotOptimize(node->observe(r, &c));
    benchmark::DoNotOptimize(c.X.data());
  }
  check.finish();
  state.SetLabel(std::string(fs::thesisSensorName(sensor)) +
                 (K == 6                          ? ", 6-state shared"
                  : sensor == fs::kCompassSensor  ? ", 4-state"
                  : sensor == fs::kOdometerSensor ? ", 5-state"
                                                  : ", 3-state"));
}
BENCHMARK_TEMPLATE(BM_LocalUpdate, 3)->Arg(0)->Arg(1)->Arg(2);
BENCHMARK_TEMPLATE(BM_LocalUpdate, 6)->Arg(0)->Arg(1)->Arg(2);

// A general robot's node: velocity layout (5 states), integrated process noise, the
// odometry twist (speed, yaw rate) with its own covariance per reading.
void BM_LocalUpdateVelocityTwist(benchmark::State& state) {
  fs::StateFusionConfig config = fs::StateFusionConfig::thesisDefaults();
  auto node = fs::makeVelocityNode(config, "odom",
                                   {fs::MeasurementKind::kBodyVelocity, fs::kBodySpeedAndYawRate});
  node->reset(0.0);
  fs::SensorReading r;
  r.z = Eigen::Vector2d(0.5, 0.1);
  r.R = Eigen::Vector2d(1e-4, 1e-4).asDiagonal();
  fs::Contribution<5> c;
  double t = 0.0;
  for (int i = 0; i < 10; ++i) {
    t += 0.02;
    r.stamp = t;
    node->observe(r, &c);
  }
  AllocationCheck check(state);
  for (auto _ : state) {
    t += 0.02;
    r.stamp = t;
    benchmark::DoNotOptimize(node->observe(r, &c));
    benchmark::DoNotOptimize(c.X.data());
  }
  check.finish();
  state.SetLabel("odometry twist, 5-state velocity layout, integrated noise");
}
BENCHMARK(BM_LocalUpdateVelocityTwist);

// Three nodes exchanging contributions; `assimilate_only` times the receivers' side.
template <int K>
struct Network {
  fs::NodeList<K> nodes;
  std::array<fs::Contribution<K>, 3> sent;
  std::array<fs::SensorReading, 3> readings;
  double t = 0.0;

  explicit Network(fs::ModelVariant variant) {
    nodes = fs::makeThesisNodes<K>(config(variant));
    for (auto& n : nodes) {
      n->reset(0.0);
      n->addControl(0.0, {0.5, 0.0});
    }
    for (int s = 0; s < 3; ++s) readings[s].z = reading(s, 0.0);
    for (int i = 0; i < 20; ++i) cycle();
  }
  void observe() {
    t += 0.1;
    for (int s = 0; s < 3; ++s) {
      readings[s].stamp = t + 0.001 * s;
      if (s != fs::kCompassSensor) readings[s].z(0) = 0.5 * t;
      nodes[s]->observe(readings[s], &sent[s]);
    }
  }
  void exchange() {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        if (i != j) nodes[i]->receive(sent[j]);
      }
      nodes[i]->assimilate();
    }
  }
  void cycle() {
    observe();
    exchange();
  }
};

template <int K>
void BM_FullCycle(benchmark::State& state) {
  Network<K> net(K == 6 ? fs::ModelVariant::kShared : fs::ModelVariant::kPerSensor);
  AllocationCheck check(state);
  for (auto _ : state) {
    net.cycle();
    benchmark::DoNotOptimize(net.nodes[0].get());
  }
  check.finish();
  state.SetLabel(K == 6 ? "3 nodes, shared 6-state model" : "3 nodes, per-sensor models");
}
BENCHMARK_TEMPLATE(BM_FullCycle, 3);
BENCHMARK_TEMPLATE(BM_FullCycle, 6);

// Receiving side only: external validation + assimilation of two contributions per node.
template <int K>
void BM_Assimilation(benchmark::State& state) {
  Network<K> net(K == 6 ? fs::ModelVariant::kShared : fs::ModelVariant::kPerSensor);
  net.observe();
  AllocationCheck check(state);
  for (auto _ : state) {
    state.PauseTiming();
    net.observe();
    state.ResumeTiming();
    net.exchange();
  }
  check.finish();
  state.SetLabel("2 contributions into each of 3 nodes");
}
BENCHMARK_TEMPLATE(BM_Assimilation, 3);
BENCHMARK_TEMPLATE(BM_Assimilation, 6);

// Baseline: the same 6-state predict + validate + update with dynamic-size matrices.
void BM_BaselineDynamicEigenUpdate(benchmark::State& state) {
  using Eigen::MatrixXd;
  using Eigen::VectorXd;
  VectorXd x = VectorXd::Zero(6);
  MatrixXd P = MatrixXd::Identity(6, 6);
  MatrixXd H = MatrixXd::Zero(3, 6);
  H(0, 0) = H(1, 1) = H(2, 2) = H(0, 4) = H(1, 5) = 1.0;
  const MatrixXd R = MatrixXd::Identity(3, 3) * 0.2;
  const MatrixXd Q = MatrixXd::Identity(6, 6) * 0.01;
  double t = 0.0;
  AllocationCheck check(state);
  check.allow();
  for (auto _ : state) {
    t += 0.1;
    MatrixXd F = MatrixXd::Identity(6, 6);
    F(0, 2) = -0.05 * std::sin(x(2));
    F(1, 2) = 0.05 * std::cos(x(2));
    x(0) += 0.05 * std::cos(x(2));
    x(1) += 0.05 * std::sin(x(2));
    P = F * P * F.transpose() + Q;
    VectorXd z(3);
    z << 0.5 * t, 0.01, 0.1;
    const VectorXd nu = z - H * x;
    const MatrixXd S = H * P * H.transpose() + R;
    const Eigen::LLT<MatrixXd> llt(S);
    benchmark::DoNotOptimize(nu.dot(llt.solve(nu)));
    const MatrixXd K = P * H.transpose() * llt.solve(MatrixXd::Identity(3, 3));
    x += K * nu;
    P = (MatrixXd::Identity(6, 6) - K * H) * P;
    benchmark::DoNotOptimize(x.data());
  }
  check.finish();
  state.SetLabel("MatrixXd EKF step, 6 states, baseline");
}
BENCHMARK(BM_BaselineDynamicEigenUpdate);

// Keeps every run's CPU time (the median when repetitions are aggregated) for the ratios.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      const std::string name = run.run_name.str();
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
      if (run.run_type == Run::RT_Aggregate || !cpu_ns_.count(name)) {
        cpu_ns_[name] = run.GetAdjustedCPUTime() * multiplier(run.time_unit);
        order_.push_back(name);
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }

  void printRatios() const {
    const auto base = cpu_ns_.find("BM_BaselineDynamicEigenUpdate");
    if (base == cpu_ns_.end()) return;
    std::printf("\nCPU time and speed-up over the dynamic-size baseline (%.3f us), same run:\n",
                base->second / 1000.0);
    bool all_met = true;
    std::vector<std::string> seen;
    for (const std::string& name : order_) {
      if (std::find(seen.begin(), seen.end(), name) != seen.end()) continue;
      seen.push_back(name);
      const double ns = cpu_ns_.at(name);
      const double ratio = base->second / ns;
      const bool update = name.rfind("BM_LocalUpdate", 0) == 0;
      if (update && ratio < 3.0) all_met = false;
      std::printf("  %-36s %9.3f us  x%5.2f%s\n", name.c_str(), ns / 1000.0, ratio,
                  update ? (ratio >= 3.0 ? "  (local update, >= 3x: met)"
                                         : "  (local update, >= 3x: NOT met)")
                         : "");
    }
    std::printf("every local update >= 3x faster than the baseline: %s\n", all_met ? "yes" : "NO");
  }

 private:
  static double multiplier(benchmark::TimeUnit unit) {
    switch (unit) {
      case benchmark::kSecond:
        return 1e9;
      case benchmark::kMillisecond:
        return 1e6;
      case benchmark::kMicrosecond:
        return 1e3;
      case benchmark::kNanosecond:
      default:
        return 1.0;
    }
  }
  std::map<std::string, double> cpu_ns_;
  std::vector<std::string> order_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.printRatios();
  benchmark::Shutdown();
  return 0;
}
