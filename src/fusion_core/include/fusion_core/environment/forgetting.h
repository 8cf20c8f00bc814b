// The forgetting factor of the dynamic cell network (thesis 4.6, eq. 4.25): the state transition
//   M_x = [[s, 1-s], [1-s, s]],  s = e^{-t/tau0}  (stay probability over the refresh period t),
// applied either to the cell's prior (pi <- M_x pi, forgetting of the a-priori information) or to a
// sensor's normalised accumulated evidence (Lambda <- M_x Lambda, forgetting of the sensor
// information). Both drift toward total ignorance (0.5, 0.5); M_x = I (s = 1) is the static
// network. Header-only: the maps apply it per cell.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fusion_core::environment {

struct ForgettingMatrix {
  double stay = 1.0;  // s = P(x_t = x_{t-1}); 1 = no forgetting

  static ForgettingMatrix identity() { return {}; }

  // s = e^{-period/tau}. tau = +inf gives the identity. Beyond period = tau ln 2 the thesis's
  // matrix would have s < 0.5 and swap occupied and free; s is clamped to 0.5 (total ignorance)
  // there. Throws std::invalid_argument for tau <= 0 or NaN, and for a negative or non-finite
  // period.
  static ForgettingMatrix fromTimeConstant(double tau, double period) {
    if (!(tau > 0.0)) {
      throw std::invalid_argument(
          "forgetting time constant tau0 must be > 0 (or inf to disable), got " +
          std::to_string(tau));
    }
    if (!(period >= 0.0) || !std::isfinite(period)) {
      throw std::invalid_argument("forgetting period must be finite and >= 0, got " +
                                  std::to_string(period));
    }
    return {std::max(0.5, std::exp(-period / tau))};
  }

  // Throws std::invalid_argument unless 0.5 <= stay <= 1 (below 0.5 M_x would swap the states).
  static ForgettingMatrix fromStayProbability(double stay) {
    if (!(stay >= 0.5 && stay <= 1.0)) {
      throw std::invalid_argument("forgetting stay probability must be in [0.5, 1], got " +
                                  std::to_string(stay));
    }
    return {stay};
  }

  bool isIdentity() const { return stay == 1.0; }

  // Contraction of the deviation from 0.5 per application: p' - 0.5 = (2s - 1)(p - 0.5).
  double contraction() const { return 2.0 * stay - 1.0; }

  // M_x^n for a real n >= 0 (n = elapsed / period: the thesis's per-period step applied n times;
  // note M(dt1) M(dt2) != M(dt1 + dt2) for the e^{-t/tau0} matrix, so lazily forgetting cells
  // must choose one of the two: `repeated(dt / period)` or `fromTimeConstant(tau, dt)`).
  ForgettingMatrix repeated(double n) const {
    if (!(n >= 0.0)) return *this;  // negative/NaN count: documented no-op (one application)
    return {0.5 * (1.0 + std::pow(contraction(), n))};
  }
};

// A forgetting factor as configured: time constant tau0 and the period at which the thesis applies
// one M_x step. tau0 = +inf disables it.
struct ForgettingFactor {
  double time_constant = INFINITY;  // s, tau0
  double period = 1.0;              // s, refresh period t of 4.25

  bool enabled() const { return std::isfinite(time_constant); }
  // One refresh period: e^{-period/tau0}.
  ForgettingMatrix perPeriod() const {
    return ForgettingMatrix::fromTimeConstant(time_constant, period);
  }
  // An arbitrary elapsed time dt: stay = e^{-dt/tau0} (4.25 with t = dt).
  ForgettingMatrix overElapsed(double dt) const {
    return ForgettingMatrix::fromTimeConstant(time_constant, dt);
  }
};

// pi <- M_x pi on P(occupied). A p outside [0, 1] or NaN is returned unchanged (documented no-op).
inline double forgetPrior(double p_occupied, const ForgettingMatrix& m) {
  if (!(p_occupied >= 0.0 && p_occupied <= 1.0)) return p_occupied;
  return m.stay * p_occupied + (1.0 - m.stay) * (1.0 - p_occupied);
}

// Normalise Lambda to (p, 1-p) with p = 1/(1+e^-l), Lambda <- M_x Lambda, back to the log ratio.
// Closed form: 2p - 1 = tanh(l/2), so l' = 2 atanh((2s-1) tanh(l/2)); exact for l = +-inf.
inline double forgetEvidenceLogRatio(double log_ratio, const ForgettingMatrix& m) {
  if (std::isnan(log_ratio) || m.isIdentity()) return log_ratio;
  return 2.0 * std::atanh(m.contraction() * std::tanh(0.5 * log_ratio));
}

inline float forgetEvidence(float log_ratio, const ForgettingMatrix& m) {
  return static_cast<float>(forgetEvidenceLogRatio(log_ratio, m));
}

}  // namespace fusion_core::environment
