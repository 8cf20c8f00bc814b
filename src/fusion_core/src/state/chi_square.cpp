#include "fusion_core/state/chi_square.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace fusion_core {
namespace state {

double regularizedGammaP(double a, double x) {
  if (x <= 0.0) {
    return 0.0;
  }
  const double log_prefactor = -x + a * std::log(x) - std::lgamma(a);
  if (x < a + 1.0) {
    // Series expansion.
    double term = 1.0 / a;
    double sum = term;
    for (int n = 1; n < 500; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::fabs(term) < std::fabs(sum) * 1e-15) {
        break;
      }
    }
    return sum * std::exp(log_prefactor);
  }
  // Continued fraction for Q(a, x) (modified Lentz).
  const double tiny = 1e-300;
  double b = x + 1.0 - a;
  double c = 1.0 / tiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < 500; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::fabs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < 1e-15) {
      break;
    }
  }
  return 1.0 - std::exp(log_prefactor) * h;
}

double chiSquareCdf(double x, int dof) { return regularizedGammaP(0.5 * dof, 0.5 * x); }

double chiSquareQuantile(double confidence, int dof) {
  if (!(confidence > 0.0 && confidence < 1.0) || dof < 1) {
    throw std::invalid_argument("chiSquareQuantile: confidence must be in (0, 1), dof >= 1");
  }
  double lo = 0.0;
  double hi = dof + 10.0 * std::sqrt(2.0 * dof) + 50.0;
  while (chiSquareCdf(hi, dof) < confidence) {
    hi *= 2.0;
  }
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chiSquareCdf(mid, dof) < confidence ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

ChiSquareGate::ChiSquareGate(double confidence) : confidence_(confidence) {
  if (!(confidence > 0.0)) {
    throw std::invalid_argument("ChiSquareGate: confidence must be positive");
  }
  thresholds_[0] = 0.0;
  for (int dof = 1; dof <= kMaxDof; ++dof) {
    thresholds_[dof] = confidence >= 1.0 ? std::numeric_limits<double>::infinity()
                                         : chiSquareQuantile(confidence, dof);
  }
}

double ChiSquareGate::threshold(int dof) const {
  if (dof < 1 || dof > kMaxDof) {
    return std::numeric_limits<double>::quiet_NaN();  // never accepts
  }
  return thresholds_[dof];
}

}  // namespace state
}  // namespace fusion_core
