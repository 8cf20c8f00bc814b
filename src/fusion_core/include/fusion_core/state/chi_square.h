#pragma once
// Chi-square gate thresholds for the internal (3.27) and external (3.58) validation tests.
// The thesis gives no gamma, confidence or dof; the filter uses dof = dim z and a
// configurable confidence (config/state_fusion.yaml).

namespace fusion_core {
namespace state {

// Regularised lower incomplete gamma function P(a, x).
double regularizedGammaP(double a, double x);

// P(chi2_dof <= x).
double chiSquareCdf(double x, int dof);

// x such that P(chi2_dof <= x) = confidence, for 0 < confidence < 1 and dof >= 1.
double chiSquareQuantile(double confidence, int dof);

// Precomputed thresholds for dof = 1..kMaxDof, so the update path does no root finding.
class ChiSquareGate {
 public:
  static constexpr int kMaxDof = 12;
  // confidence >= 1 disables the gate (every datum passes).
  explicit ChiSquareGate(double confidence = 0.99);
  double threshold(int dof) const;
  bool accepts(double statistic, int dof) const { return statistic <= threshold(dof); }
  double confidence() const { return confidence_; }

 private:
  double confidence_;
  double thresholds_[kMaxDof + 1];
};

}  // namespace state
}  // namespace fusion_core
