// Borenstein and Koren's histogram grid (HIMM, thesis 4.4.2) as an independent reference, and the
// cell-network configuration that reproduces its counts exactly. The classic update: the cell at
// the measured range on the acoustic axis gains +increment (3), the cells crossed by the beam lose
// decrement (1), counts stay in [0, max_count] (0..15); a cell is occupied when its count reaches
// `threshold`. (Thesis Fig 4-7's values are not in the text; these are Borenstein and Koren's.)
#pragma once

#include "fusion_core/environment/cell_belief.h"

namespace fusion_core::environment {

struct HistogramGridParameters {
  int increment = 3;   // count added to the detected cell
  int decrement = 1;   // count removed from a cell the beam passed through
  int max_count = 15;  // counts are bounded to [0, max_count]
  int threshold = 4;   // occupied when count >= threshold (application choice; 4 = two hits)
};

// The classic count update. `detected`: the cell holds the echo; otherwise the beam crossed it.
int histogramUpdate(int count, bool detected, const HistogramGridParameters& p);

// Cell-network form: identity CPT, prior 0.5, one log-ratio step `step` per count unit, the count
// c stored as l = (c - max_count/2) step so that the bound max_count/2 step is the count range.
// A detected cell gets lambda_ext = (e^{increment step}, 1), a crossed one (1, e^{decrement step}).
// step = 0.25 (a power of two) keeps every l exactly representable, also in the maps' floats.
struct HistogramGridConfiguration {
  double step = 0.25;
  double bound = 0.0;              // |l| <= bound = max_count/2 step
  double initial_log_ratio = 0.0;  // count 0 = -bound
  Likelihood detected;
  Likelihood crossed;
  double occupied_belief = 0.5;  // belief >= this <=> count >= threshold
  static constexpr Reliability kReliability{1.0f, 0.0f};
  static constexpr double kPrior = 0.5;

  int count(double log_ratio) const;  // nearest count of a stored log ratio
};

// Throws std::invalid_argument for non-positive step/increment/decrement/max_count or a threshold
// outside [1, max_count].
HistogramGridConfiguration histogramGridConfiguration(const HistogramGridParameters& p,
                                                      double step = 0.25);

}  // namespace fusion_core::environment
