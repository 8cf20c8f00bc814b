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
// continuous white-noise density (`dt`).

#include "fusion_core/state/state_layout.h"
#include "fusion_core/state/state_types.h"
#include "fusion_core/state/vehicle_model.h"

#include <cmath>

namespace fusion_core {
namespace state {

enum class CompassDiscretisation { kEuler, kExact, kLiteral };
enum class BiasModel { kRandomWalk, kLiteral };
enum class NoiseScaling { kDtSquared, kDt };

struct ProcessModelParameters {
  double compass_time_constant = 4.0;  // tau, s (3.81)
  CompassDiscretisation compass_discretisation = CompassDiscretisation::kEuler;
  BiasModel bias_model = BiasModel::kRandomWalk;
  NoiseScaling noise_scaling = NoiseScaling::kDtSquared;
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
    Matrix F = Matrix::Identity();
    const double d = u.speed * dt;
    const double theta = x(kTheta);
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    F(kX, kTheta) = -d * s;
    F(kY, kTheta) = d * c;
    Vector next = x;
    next(kX) += d * c;
    next(kY) += d * s;
    next(kTheta) = wrapAngle(theta + u.turn_rate * dt);
    if constexpr (Layout::kCompassLag >= 0) {
      constexpr int l = Layout::kCompassLag;
      const double tau = parameters_.compass_time_constant;
      const double lag_error = wrapAngle(theta - x(l));
      double a = dt / tau;  // weight of theta in the lag update
      double b = 1.0 - a;   // weight of theta_c
      switch (parameters_.compass_discretisation) {
        case CompassDiscretisation::kEuler:
          next(l) = wrapAngle(x(l) + a * lag_error);
          break;
        case CompassDiscretisation::kExact:
          a = 1.0 - std::exp(-dt / tau);
          b = 1.0 - a;
          next(l) = wrapAngle(x(l) + a * lag_error);
          break;
        case CompassDiscretisation::kLiteral:
          a = 1.0 / tau;
          b = -1.0 / tau;
          next(l) = wrapAngle(a * lag_error);
          break;
      }
      F(l, kTheta) = a;
      F(l, l) = b;
    }
    if constexpr (Layout::kBiasX >= 0) {
      if (parameters_.bias_model == BiasModel::kLiteral) {
        F(Layout::kBiasX, Layout::kBiasX) = 0.0;
        F(Layout::kBiasY, Layout::kBiasY) = 0.0;
        next(Layout::kBiasX) = 0.0;
        next(Layout::kBiasY) = 0.0;
      }
    }
    x = next;
    P = F * P * F.transpose();
  }

  // Process noise of a whole prediction interval dt (3.66).
  void addNoise(Matrix& P, double dt) const {
    const double scale = parameters_.noise_scaling == NoiseScaling::kDtSquared ? dt * dt : dt;
    P += scale * noise_;
  }

  const ProcessModelParameters& parameters() const { return parameters_; }
  const Matrix& noise() const { return noise_; }

 private:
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
  double t = t_from;
  while (t < t_to) {
    const double next = std::fmin(controls.nextChangeAfter(t), t_to);
    model.propagate(x, P, controls.at(t), next - t);
    t = next;
  }
  model.addNoise(P, t_to - t_from);
  P = 0.5 * (P + P.transpose()).eval();
}

}  // namespace state
}  // namespace fusion_core
