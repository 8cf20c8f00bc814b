#include "fusion_core/environment/elfes_grid.h"

#include <cmath>

namespace fusion_core::environment {
namespace {

double normalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// integral_a^b p(r|z) dz for the Gaussian model (symmetric in r and z).
double mass(double reading, double a, double b, double sigma) {
  return normalCdf((b - reading) / sigma) - normalCdf((a - reading) / sigma);
}

}  // namespace

double elfesUpdate(double p, double p_r_occupied, double p_r_free) {
  if (!(p_r_occupied >= 0.0) || !(p_r_free >= 0.0) || !std::isfinite(p_r_occupied) ||
      !std::isfinite(p_r_free))
    return p;
  const double occupied = p_r_occupied * p;
  const double total = occupied + p_r_free * (1.0 - p);
  if (!(total > 0.0)) return p;
  return occupied / total;
}

double gaussianRangeDensity(double reading, double z, double sigma) {
  const double d = (reading - z) / sigma;
  return std::exp(-0.5 * d * d) / (sigma * std::sqrt(2.0 * M_PI));
}

Likelihood ElfesLineSensor::likelihood(double reading, double cell_centre, double cell_size) const {
  const double a = cell_centre - 0.5 * cell_size;
  const double b = cell_centre + 0.5 * cell_size;
  const double in_cell = mass(reading, a, b, sigma);
  const double on_beam = mass(reading, 0.0, max_range, sigma);
  return {in_cell / cell_size, (on_beam - in_cell) / (max_range - cell_size)};
}

}  // namespace fusion_core::environment
