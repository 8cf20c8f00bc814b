#pragma once
// State vectors of the vehicle model (thesis 3.83 and appendix D). Every layout starts with
// the common states (x, y, theta) in the map frame, REP-103: metres, theta in radians,
// counter-clockwise from the x axis. Sensor-augmented states follow:
//   theta_c      the compass's first-order lag output (3.81), tau = 4 s
//   x_e, y_e     the odometer's random-walk position biases (3.82)
// An index of -1 means the layout does not have that state.

namespace fusion_core {
namespace state {

constexpr int kCommonDim = 3;
constexpr int kX = 0;
constexpr int kY = 1;
constexpr int kTheta = 2;

// Appendix D variant B, beacon node: (x, y, theta).
struct CommonLayout {
  static constexpr int kDim = 3;
  static constexpr int kCompassLag = -1;
  static constexpr int kBiasX = -1;
  static constexpr int kBiasY = -1;
};

// Appendix D variant B, compass node (D.34): (x, y, theta, theta_c).
struct CompassLayout {
  static constexpr int kDim = 4;
  static constexpr int kCompassLag = 3;
  static constexpr int kBiasX = -1;
  static constexpr int kBiasY = -1;
};

// Appendix D variant B, odometer node (D.38): (x, y, theta, x_e, y_e).
struct OdometerLayout {
  static constexpr int kDim = 5;
  static constexpr int kCompassLag = -1;
  static constexpr int kBiasX = 3;
  static constexpr int kBiasY = 4;
};

// Appendix D variant A (D.22), shared by every node and the centralized filter:
// (x, y, theta, theta_c, x_e, y_e).
struct SharedLayout {
  static constexpr int kDim = 6;
  static constexpr int kCompassLag = 3;
  static constexpr int kBiasX = 4;
  static constexpr int kBiasY = 5;
};

// Bit mask of the angular states of a layout (theta and theta_c), used to wrap them and to
// pick the 2*pi branch of received heading information.
template <typename Layout>
constexpr unsigned angularStates() {
  return (1u << kTheta) | (Layout::kCompassLag >= 0 ? (1u << Layout::kCompassLag) : 0u);
}

}  // namespace state
}  // namespace fusion_core
