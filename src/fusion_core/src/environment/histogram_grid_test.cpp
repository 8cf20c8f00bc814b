#include "fusion_core/environment/histogram_grid.h"

#include "fusion_core/environment/cell_network.h"

#include <gtest/gtest.h>

#include <random>

namespace fusion_core::environment {
namespace {

TEST(HistogramGrid, ClassicCounts) {
  const HistogramGridParameters p;
  EXPECT_EQ(histogramUpdate(0, true, p), 3);
  EXPECT_EQ(histogramUpdate(14, true, p), 15);
  EXPECT_EQ(histogramUpdate(0, false, p), 0);
  EXPECT_EQ(histogramUpdate(5, false, p), 4);
}

// The network configuration reproduces the counts and the occupancy decisions exactly, in the maps'
// float store and in the double reference network, over random reading sequences.
TEST(HistogramGrid, NetworkReproducesTheCounts) {
  std::mt19937_64 rng(23);
  for (int threshold : {1, 4, 8, 15}) {
    HistogramGridParameters p;
    p.threshold = threshold;
    const HistogramGridConfiguration c = histogramGridConfiguration(p);
    for (int trial = 0; trial < 20; ++trial) {
      int count = 0;
      float stored = static_cast<float>(c.initial_log_ratio);
      CellNetwork net(HistogramGridConfiguration::kPrior, c.bound);
      const int s = net.addSensor("sonar");
      // Bring the network's accumulated evidence to count 0 (the lower bound).
      for (int k = 0; k < 20; ++k)
        net.observe(s, c.crossed, HistogramGridConfiguration::kReliability);
      const double hit_rate = 0.2 + 0.6 * (trial % 5) / 4.0;
      for (int t = 0; t < 300; ++t) {
        const bool detected = std::uniform_real_distribution<double>(0, 1)(rng) < hit_rate;
        count = histogramUpdate(count, detected, p);
        const Likelihood& reading = detected ? c.detected : c.crossed;
        stored = accumulate(stored, reading, static_cast<float>(c.bound));
        net.observe(s, reading, HistogramGridConfiguration::kReliability);
        ASSERT_EQ(c.count(stored), count);
        ASSERT_NEAR(stored, (count - 0.5 * p.max_count) * c.step, 0.0);  // exact in float
        ASSERT_EQ(c.count(net.logRatio(s)), count);
        const CellMessage m = message(stored, HistogramGridConfiguration::kReliability);
        const bool occupied =
            belief(HistogramGridConfiguration::kPrior, &m, 1) >= c.occupied_belief;
        ASSERT_EQ(occupied, count >= p.threshold) << count;
        ASSERT_EQ(net.belief() >= c.occupied_belief, count >= p.threshold) << count;
      }
    }
  }
}

TEST(HistogramGrid, RejectsBadParameters) {
  HistogramGridParameters p;
  EXPECT_THROW(histogramGridConfiguration(p, 0.0), std::invalid_argument);
  EXPECT_THROW(histogramGridConfiguration(p, std::nan("")), std::invalid_argument);
  p.threshold = 16;
  EXPECT_THROW(histogramGridConfiguration(p), std::invalid_argument);
  p = HistogramGridParameters();
  p.increment = 0;
  EXPECT_THROW(histogramGridConfiguration(p), std::invalid_argument);
}

}  // namespace
}  // namespace fusion_core::environment
