#pragma once
// Process model of a node: the unicycle for (x, y, theta) plus the sensor-augmented states
// of its layout, and the appendix-D process noise G Q G^T.
//
// Appendix D as printed has OCR/typesetting slips (thesis digest 10.3). Used here:
//  * heading Jacobian entries -D sin(theta) and +D cos(theta) (printed "-dt V", "-dt V theta");
//  * compass lag row: `euler` [0 0 dt/tau 1-dt/tau] (default, "modelo de primer orden"),
//    `exact` [0 0 1-e^(-dt/tau) e^(-dt/tau)], or `literal` [0 0 1/tau -1/tau] as printed;
//  * odometer bias rows: `random_walk` identity (default, eq. 3.82) or `literal` zero rows.
// The noise is added once per prediction interval dt (3.66): P += s(dt) * W, with W the
// per-state noise matrix built from Q and the selection part of G, and s(dt) = dt^2 because
// appendix D's G is dt times a selection matrix (`dt_squared`, default), or s(dt) = dt for a
// continuous white-noise density (`dt`). Both depend on how the interval is split (a node
// called ten times as often adds a tenth, or a hundredth, of the noise per call).
//
// `integrated` (the default for robots other than the thesis's) makes the covariance
// independent of the call rate: W is a continuous white-noise density (state unit^2 / s) and
// each segment of constant control adds
//   Qd(dt) = integral_0^dt Phi(dt - s) W Phi(dt - s)^T ds,
// with Phi(tau) the transition of the model linearised at the segment's start (exact for the
// nilpotent unicycle Jacobian, with the exact exponential for the compass lag). The integral
// is a 3-point Gauss-Legendre sum, exact for the polynomial part, so one step of dt and ten
// steps of dt/10 give the same covariance (tested). In this mode F is Phi(dt) (the compass lag
// uses the exact exponential) and, for layouts whose speed and turn rate are a control
// input, the control's own noise density enters as B Sigma_u B^T.

#include "fusion_core/state/state_layout.h"
#include "fusion_core/state/state_types.h"
#include "fusion_core/state/vehicle_model.h"

#include <cmath>

namespace fusion_core {
namespace state {

enum class CompassDiscretisation { kEuler, kExact, kLiteral };
enum class BiasModel { kRandomWalk, kLiteral };
enum class NoiseScaling { kDtSquared, kDt, kIntegrated };

struct ProcessModelParameters {
  double compass_time_constant = 4.0;  // tau, s (3.81)
  CompassDiscretisation compass_discretisation = CompassDiscretisation::kEuler;
  BiasModel bias_model = BiasModel::kRandomWalk;
  NoiseScaling noise_scaling = NoiseScaling::kDtSquared;
  // kIntegrated, layouts with a control input: white-noise densities of the demanded speed
  // (m^2/s^2 per Hz = m^2/s) and turn rate (rad^2/s).
  double speed_noise_density = 0.0;
  double turn_rate_noise_density = 0.0;
};

template <typename Layout>
class ProcessModel {
 public:
  static constexpr int N = Layout::kDim;
  using Vector = StateVector<N>;
  using Matrix = StateMatrix<N>;

  ProcessModel() = default;
  // noise: W, the N x N matrix with P += s(dt) W per prediction (G Q G^T / dt^2 in appendix D).
  ProcessModel(const ProcessModelParameters& parameters, const Matrix& noise)
      : parameters_(parameters), noise_(noise) {}

  // Propagates mean and covariance over one segment of constant control (no noise).
  void propagate(Vector& x, Matrix& P, const Control& u, double dt) const {
    Matrix F;
    advanceMean(x, u, dt, F);
    P = F * P * F.transpose();
  }

  // kIntegrated: one segment of constant control with the process noise integrated over it,
  // P = F P F^T + Qd(dt) (see the header comment).
  void step(Vector& x, Matrix& P, const Control& u, double dt) const {
    Matrix F;
    const Vector start = x;
    advanceMean(x, u, dt, F);
    P = F * P * F.transpose() + integratedNoise(start, u, dt);
  }

  // Qd(dt) about the state x at the segment's start (kIntegrated).
  Matrix integratedNoise(const Vector& x, const Control& u, double dt) const {
    Matrix W = noise_;
    const double c = std::cos(x(kTheta));
    const double s = std::sin(x(kTheta));
    if constexpr (Layout::kVelocity < 0) {
      // Control-input noise through B = df/du: speed along the heading, turn rate on theta.
      const double qv = parameters_.speed_noise_density;
      W(kX, kX) += qv * c * c;
      W(kX, kY) += qv * c * s;
      W(kY, kX) += qv * c * s;
      W(kY, kY) += qv * s * s;
      W(kTheta, kTheta) += parameters_.turn_rate_noise_density;
    }
    // 3-point Gauss-Legendre nodes and weights on [0, dt].
    static constexpr double kNode = 0.7745966692414834;  // sqrt(3/5)
    const double half = 0.5 * dt;
    const double taus[3] = {half * (1.0 + kNode), half, half * (1.0 - kNode)};
    const double weights[3] = {half * 5.0 / 9.0, half * 8.0 / 9.0, half * 5.0 / 9.0};
    Matrix Q = Matrix::Zero();
    for (int k = 0; k < 3; ++k) {
      const Matrix Phi = transition(x, u, taus[k], c, s);
      Q.noalias() += weights[k] * (Phi * W * Phi.transpose());
    }
    return Q;
  }

  // Process noise of a whole prediction interval dt (3.66); nothing in kIntegrated mode,
  // where step() adds it per segment.
  void addNoise(Matrix& P, double dt) const {
    if (parameters_.noise_scaling == NoiseScaling::kIntegrated) return;
    const double scale = parameters_.noise_scaling == NoiseScaling::kDtSquared ? dt * dt : dt;
    P += scale * noise_;
  }

  const ProcessModelParameters& parameters() const { return parameters_; }
  const Matrix& noise() const { return noise_; }

 private:
  bool integrated() const { return parameters_.noise_scaling == NoiseScaling::kIntegrated; }

  // Speed and turn rate of the segment: the control input, or the velocity states.
  void rates(const Vector& x, const Control& u, double& v, double& w) const {
    if constexpr (Layout::kVelocity >= 0) {
      v = x(Layout::kVelocity);
      w = x(Layout::kYawRate);
    } else {
      v = u.speed;
      w = u.turn_rate;
    }
  }

  // The transition Phi(tau) of the model linearised at x: F of an Euler step of tau, plus
  // (kIntegrated) the second-order term of the velocity layout and the exact compass lag.
  Matrix transition(const Vector& x, const Control& u, double tau) const {
    return transition(x, u, tau, std::cos(x(kTheta)), std::sin(x(kTheta)));
  }
  // The same with c = cos(theta), s = sin(theta) already known.
  Matrix transition(const Vector& x, const Control& u, double tau, double c, double s) const {
    Matrix F = Matrix::Identity();
    double v, w;
    rates(x, u, v, w);
    F(kX, kTheta) = -v * tau * s;
    F(kY, kTheta) = v * tau * c;
    if constexpr (Layout::kVelocity >= 0) {
      F(kX, Layout::kVelocity) = tau * c;
      F(kY, Layout::kVelocity) = tau * s;
      F(kTheta, Layout::kYawRate) = tau;
      if (integrated()) {  // A^2 tau^2 / 2: yaw-rate error turns into position error
        F(kX, Layout::kYawRate) = -0.5 * v * tau * tau * s;
        F(kY, Layout::kYawRate) = 0.5 * v * tau * tau * c;
      }
    }
    if constexpr (Layout::kCompassLag >= 0) {
      constexpr int l = Layout::kCompassLag;
      double a, b;
      lagWeights(tau, a, b);
      F(l, kTheta) = a;
      F(l, l) = b;
    }
    if constexpr (Layout::kBiasX >= 0) {
      if (parameters_.bias_model == BiasModel::kLiteral) {
        F(Layout::kBiasX, Layout::kBiasX) = 0.0;
        F(Layout::kBiasY, Layout::kBiasY) = 0.0;
      }
    }
    return F;
  }

  // Weights of theta (a) and theta_c (b) in the lag update over dt.
  void lagWeights(double dt, double& a, double& b) const {
    const double tau = parameters_.compass_time_constant;
    CompassDiscretisation d = parameters_.compass_discretisation;
    if (integrated()) d = CompassDiscretisation::kExact;
    switch (d) {
      case CompassDiscretisation::kExact:
        a = 1.0 - std::exp(-dt / tau);
        b = 1.0 - a;
        break;
      case CompassDiscretisation::kLiteral:
        a = 1.0 / tau;
        b = -1.0 / tau;
        break;
      case CompassDiscretisation::kEuler:
      default:
        a = dt / tau;
        b = 1.0 - a;
        break;
    }
  }

  // Mean over one segment (Euler step of 3.80, velocity states held) and its F.
  void advanceMean(Vector& x, const Control& u, double dt, Matrix& F) const {
    const double theta = x(kTheta);
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    F = transition(x, u, dt, c, s);
    double v, w;
    rates(x, u, v, w);
    const double d = v * dt;
    Vector next = x;
    next(kX) += d * c;
    next(kY) += d * s;
    next(kTheta) = wrapAngle(theta + w * dt);
    if constexpr (Layout::kCompassLag >= 0) {
      constexpr int l = Layout::kCompassLag;
      const double lag_error = wrapAngle(theta - x(l));
      double a, b;
      lagWeights(dt, a, b);
      const bool literal =
          !integrated() && parameters_.compass_discretisation == CompassDiscretisation::kLiteral;
      next(l) = literal ? wrapAngle(a * lag_error) : wrapAngle(x(l) + a * lag_error);
    }
    if constexpr (Layout::kBiasX >= 0) {
      if (parameters_.bias_model == BiasModel::kLiteral) {
        next(Layout::kBiasX) = 0.0;
        next(Layout::kBiasY) = 0.0;
      }
    }
    x = next;
  }

  ProcessModelParameters parameters_;
  Matrix noise_ = Matrix::Zero();
};

// Piecewise prediction from t_from to t_to across the control changes of the schedule, then
// the process noise of the whole interval.
template <typename Layout>
void predictAcrossControls(const ProcessModel<Layout>& model, const ControlSchedule& controls,
                           double t_from, double t_to, StateVector<Layout::kDim>& x,
                           StateMatrix<Layout::kDim>& P) {
  if (!(t_to > t_from)) {
    return;
  }
  const bool integrated = model.parameters().noise_scaling == NoiseScaling::kIntegrated;
  double t = t_from;
  while (t < t_to) {
    const double next = std::fmin(controls.nextChangeAfter(t), t_to);
    if (integrated) {
      model.step(x, P, controls.at(t), next - t);
    } else {
      model.propagate(x, P, controls.at(t), next - t);
    }
    t = next;
  }
  model.addNoise(P, t_to - t_from);  // the thesis's forms: once per interval
  P = 0.5 * (P + P.transpose()).eval();
}

}  // namespace state
}  // namespace fusion_core
