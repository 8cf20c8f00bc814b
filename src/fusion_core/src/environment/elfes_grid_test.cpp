#include "fusion_core/environment/elfes_grid.h"

#include "fusion_core/environment/cell_network.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fusion_core::environment {
namespace {

TEST(ElfesGrid, RecursionIsBayesRule) {
  EXPECT_NEAR(elfesUpdate(0.5, 0.7, 0.2), 0.7 / 0.9, 1e-15);
  EXPECT_NEAR(elfesUpdate(0.2, 0.6, 0.3), 0.12 / (0.12 + 0.24), 1e-15);
  EXPECT_DOUBLE_EQ(elfesUpdate(0.3, std::nan(""), 0.2), 0.3);  // documented no-op
  EXPECT_DOUBLE_EQ(elfesUpdate(0.3, 0.0, 0.0), 0.3);
  EXPECT_NEAR(gaussianRangeDensity(2.0, 2.0, 0.12), 1.0 / (0.12 * std::sqrt(2 * M_PI)), 1e-12);
}

// Claim 3: CPT = identity, lambda_ext = (p(r|occ), p(r|free)), no bound: the network posterior is
// Elfes' recursion (4.7) for any sequence of readings, to 1e-12.
TEST(ElfesGrid, NetworkEqualsElfesRecursion) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const double prior = 0.02 + 0.96 * u(rng);
    CellNetwork net(prior, kElfesEvidenceBound);
    const int sensor = net.addSensor("elfes");
    double elfes = prior;
    double log_ratio = 0.0;  // the maps' compact store, double form
    for (int t = 0; t < 40; ++t) {
      const double p_occ = 0.01 + 3.0 * u(rng);
      const double p_free = 0.01 + 3.0 * u(rng);
      elfes = elfesUpdate(elfes, p_occ, p_free);
      net.observe(sensor, {p_occ, p_free}, kElfesReliability);
      log_ratio = accumulateLogRatio(log_ratio, {p_occ, p_free}, kElfesEvidenceBound);
      const CellMessage m = messageFromLogRatio(log_ratio, kElfesReliability);
      ASSERT_NEAR(net.belief(), elfes, 1e-12) << trial << " " << t;
      ASSERT_NEAR(belief(prior, &m, 1), elfes, 1e-12) << trial << " " << t;
    }
  }
}

// Claim 4: z = 2 m, sigma = 0.12, five identical readings: the occupancy of the cell at 2 m rises
// with every reading, and ends higher with 20 cm cells than with 5 cm cells.
TEST(ElfesGrid, OneDimensionalExample) {
  const ElfesLineSensor sensor;  // sigma 0.12 m over a 5 m beam
  double final_belief[2];
  int i = 0;
  for (double cell : {0.05, 0.20}) {
    CellNetwork net(0.5, kElfesEvidenceBound);
    const int s = net.addSensor("sonar");
    double previous = net.belief();
    for (int t = 0; t < 5; ++t) {
      net.observe(s, sensor.likelihood(2.0, 2.0, cell), kElfesReliability);
      EXPECT_GT(net.belief(), previous) << cell << " m cells, reading " << t;
      previous = net.belief();
    }
    // Cells more than 4 sigma away from the target lose occupancy.
    CellNetwork far(0.5, kElfesEvidenceBound);
    const int sf = far.addSensor("sonar");
    far.observe(sf, sensor.likelihood(2.0, 2.5, cell), kElfesReliability);
    EXPECT_LT(far.belief(), 0.5);
    final_belief[i++] = previous;
  }
  EXPECT_GT(final_belief[1], final_belief[0]);
  // After one reading the difference is already visible (not only after saturation).
  const Likelihood l5 = sensor.likelihood(2.0, 2.0, 0.05), l20 = sensor.likelihood(2.0, 2.0, 0.20);
  EXPECT_GT(elfesUpdate(0.5, l20.occupied, l20.free), elfesUpdate(0.5, l5.occupied, l5.free));
}

}  // namespace
}  // namespace fusion_core::environment
