// Elfes' occupancy grid (thesis 4.4.1) as an independent reference, and the configuration under
// which the cell network reproduces it exactly: CPT = identity, lambda_ext = (p(r|occ), p(r|free)),
// no evidence bound (thesis: equivalence conditions (a), (b) of 4.4.1; Fig 4-6 = Fig 4-4).
#pragma once

#include "fusion_core/environment/cell_belief.h"

#include <limits>

namespace fusion_core::environment {

// Elfes' recursion (4.7): P(occ | r_1..r_t+1) from P(occ | r_1..r_t) and the reading's likelihoods.
// Returns p unchanged for unusable likelihoods (NaN, negative, both zero).
double elfesUpdate(double p_occupied, double p_reading_given_occupied, double p_reading_given_free);

// The Gaussian range model (4.9): p(r | z) = exp(-(r-z)^2 / (2 sigma^2)) / (sigma sqrt(2 pi)).
double gaussianRangeDensity(double reading, double z, double sigma);

// 1-D sensor of the thesis's example (Fig 4-4): one target somewhere on the beam [0, max_range],
// a-priori uniform, range reading r ~ (4.9) around it. For the cell [c - w/2, c + w/2] the total
// probability theorem (4.8) gives
//   p(r | occ) = (1/w) integral over the cell of p(r|z) dz,
//   p(r | free) = (1/(max_range - w)) integral over the rest of the beam of p(r|z) dz,
// i.e. the target is in the cell or elsewhere. Interpretation: the thesis shows only the plots.
struct ElfesLineSensor {
  double sigma = 0.12;     // m, standard deviation of 4.9 (the thesis calls it "varianza")
  double max_range = 5.0;  // m, length of the beam where the target may be
  Likelihood likelihood(double reading, double cell_centre, double cell_size) const;
};

// The network configuration of Elfes' grid.
constexpr Reliability kElfesReliability{1.0f, 0.0f};  // CPT = identity
constexpr double kElfesEvidenceBound = std::numeric_limits<double>::infinity();

}  // namespace fusion_core::environment
