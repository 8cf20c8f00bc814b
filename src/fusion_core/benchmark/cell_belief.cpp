// The per-cell Bayesian network on the maps' hot path (cell_belief.h, forgetting.h, sensor models):
// cost of one reading (CPT lookup + accumulate), of a belief over two sensors, of forgetting, and
// of the reference CellNetwork (polytree message passing) for comparison.
#include "fusion_core/environment/cell_belief.h"
#include "fusion_core/environment/cell_network.h"
#include "fusion_core/environment/forgetting.h"
#include "fusion_core/environment/sensor_model.h"

#include <benchmark/benchmark.h>

#include <vector>

using namespace fusion_core::environment;

namespace {

constexpr int kCells = 4096;

void BM_AccumulateReading(benchmark::State& state) {
  const SonarModel sonar;
  std::vector<float> log_ratio(kCells, 0.0f);
  std::vector<Reliability> reliability(kCells);
  const Likelihood reading{0.7, 0.2};
  for (auto _ : state) {
    for (int c = 0; c < kCells; ++c) {
      reliability[c] = sonar.reliability(0.3 + 0.001 * c, 0.0001 * c);
      log_ratio[c] = accumulate(log_ratio[c], reading);
    }
    benchmark::DoNotOptimize(log_ratio.data());
  }
  state.SetItemsProcessed(state.iterations() * kCells);
}
BENCHMARK(BM_AccumulateReading);

void BM_BeliefTwoSensors(benchmark::State& state) {
  std::vector<float> sonar(kCells), vision(kCells);
  for (int c = 0; c < kCells; ++c) {
    sonar[c] = 0.001f * c - 2.0f;
    vision[c] = 1.0f - 0.0005f * c;
  }
  const Reliability rs{0.9f, 0.12f}, rv{0.78f, 0.24f};
  double sum = 0.0;
  for (auto _ : state) {
    for (int c = 0; c < kCells; ++c) {
      const CellMessage m[2] = {message(sonar[c], rs), message(vision[c], rv)};
      sum += belief(0.5, m, 2);
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kCells);
}
BENCHMARK(BM_BeliefTwoSensors);

void BM_ForgetEvidence(benchmark::State& state) {
  std::vector<float> log_ratio(kCells);
  for (int c = 0; c < kCells; ++c) log_ratio[c] = 0.001f * c - 2.0f;
  const ForgettingMatrix m = ForgettingMatrix::fromTimeConstant(10.0, 1.0);
  for (auto _ : state) {
    for (float& l : log_ratio) l = forgetEvidence(l, m);
    benchmark::DoNotOptimize(log_ratio.data());
    for (int c = 0; c < kCells; ++c) log_ratio[c] = 0.001f * c - 2.0f;
  }
  state.SetItemsProcessed(state.iterations() * kCells);
}
BENCHMARK(BM_ForgetEvidence);

void BM_CellNetworkReference(benchmark::State& state) {
  CellNetwork net(0.5);
  const int s = net.addSensor("sonar");
  const int v = net.addSensor("vision");
  double sum = 0.0;
  for (auto _ : state) {
    net.observe(s, {0.7, 0.2}, {0.9f, 0.12f});
    net.observe(v, {0.2, 0.7}, {0.78f, 0.24f});
    sum += net.belief();
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CellNetworkReference);

}  // namespace

BENCHMARK_MAIN();
