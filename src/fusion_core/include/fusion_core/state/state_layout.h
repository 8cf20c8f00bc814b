#pragma once
// State vectors of the vehicle model (thesis 3.83 and appendix D). Every layout starts with
// the common states (x, y, theta) in the map frame, REP-103: metres, theta in radians,
// counter-clockwise from the x axis. Sensor-augmented states follow:
//   theta_c      the compass's first-order lag output (3.81), tau = 4 s
//   x_e, y_e     the odometer's random-walk position biases (3.82)
//   v, omega     body speed (m/s, forward) and yaw rate (rad/s, CCW), velocity layout only
// An index of -1 means the layout does not have that state.
//
// Every contribution carries the id of the layout of its exchanged states, so that a node
// rejects (and counts) data of another layout instead of adding it to the wrong states.

#include <cstdint>
#include <string>
#include <vector>

namespace fusion_core {
namespace state {

enum class LayoutId : std::uint8_t {
  kUnknown = 0,
  kCommon = 1,        // (x, y, theta): thesis variant B exchange, unicycle with control input
  kThesisShared = 2,  // (x, y, theta, theta_c, x_e, y_e): thesis variant A
  kVelocity = 3,      // (x, y, theta, v, omega): robots whose odometry gives a twist
  kCompass = 4,       // (x, y, theta, theta_c): a variant-B compass node's own state
  kOdometer = 5,      // (x, y, theta, x_e, y_e): a variant-B odometer node's own state
};

// "common", "thesis_shared", "velocity", "compass", "odometer", "unknown".
const char* layoutName(LayoutId id);

// The layout of a K-state exchange when the sender does not say (K = 3, 5, 6).
constexpr LayoutId defaultExchangedLayout(int k) {
  return k == 3   ? LayoutId::kCommon
         : k == 5 ? LayoutId::kVelocity
         : k == 6 ? LayoutId::kThesisShared
                  : LayoutId::kUnknown;
}

constexpr int kCommonDim = 3;
constexpr int kX = 0;
constexpr int kY = 1;
constexpr int kTheta = 2;

// Appendix D variant B, beacon node: (x, y, theta).
struct CommonLayout {
  static constexpr LayoutId kId = LayoutId::kCommon;
  static constexpr int kVelocity = -1;
  static constexpr int kYawRate = -1;
  static constexpr int kDim = 3;
  static constexpr int kCompassLag = -1;
  static constexpr int kBiasX = -1;
  static constexpr int kBiasY = -1;
};

// Appendix D variant B, compass node (D.34): (x, y, theta, theta_c).
struct CompassLayout {
  static constexpr LayoutId kId = LayoutId::kCompass;
  static constexpr int kVelocity = -1;
  static constexpr int kYawRate = -1;
  static constexpr int kDim = 4;
  static constexpr int kCompassLag = 3;
  static constexpr int kBiasX = -1;
  static constexpr int kBiasY = -1;
};

// Appendix D variant B, odometer node (D.38): (x, y, theta, x_e, y_e).
struct OdometerLayout {
  static constexpr LayoutId kId = LayoutId::kOdometer;
  static constexpr int kVelocity = -1;
  static constexpr int kYawRate = -1;
  static constexpr int kDim = 5;
  static constexpr int kCompassLag = -1;
  static constexpr int kBiasX = 3;
  static constexpr int kBiasY = 4;
};

// Appendix D variant A (D.22), shared by every node and the centralized filter:
// (x, y, theta, theta_c, x_e, y_e).
struct SharedLayout {
  static constexpr LayoutId kId = LayoutId::kThesisShared;
  static constexpr int kVelocity = -1;
  static constexpr int kYawRate = -1;
  static constexpr int kDim = 6;
  static constexpr int kCompassLag = 3;
  static constexpr int kBiasX = 4;
  static constexpr int kBiasY = 5;
};

// Velocity layout: (x, y, theta, v, omega), a unicycle whose speed and yaw rate are states
// (random walks driven by the process noise) instead of a control input, for robots whose
// odometry reports a twist and for yaw-rate gyros.
struct VelocityLayout {
  static constexpr LayoutId kId = LayoutId::kVelocity;
  static constexpr int kDim = 5;
  static constexpr int kCompassLag = -1;
  static constexpr int kBiasX = -1;
  static constexpr int kBiasY = -1;
  static constexpr int kVelocity = 3;
  static constexpr int kYawRate = 4;
};

// The layout id of the first K states of Layout (what a node exchanges).
template <typename Layout, int K>
constexpr LayoutId exchangedLayout() {
  return K == Layout::kDim ? Layout::kId : K == 3 ? LayoutId::kCommon : LayoutId::kUnknown;
}

// Bit mask of the angular states of a layout (theta and theta_c), used to wrap them and to
// pick the 2*pi branch of received heading information.
template <typename Layout>
constexpr unsigned angularStates() {
  return (1u << kTheta) | (Layout::kCompassLag >= 0 ? (1u << Layout::kCompassLag) : 0u);
}

// Names of the states of a layout, in order ("x", "y", "theta", "theta_c", "x_e", "y_e",
// "v", "omega").
template <typename Layout>
std::vector<std::string> stateNames() {
  std::vector<std::string> names{"x", "y", "theta"};
  names.resize(Layout::kDim);
  if (Layout::kCompassLag >= 0) names[Layout::kCompassLag] = "theta_c";
  if (Layout::kBiasX >= 0) names[Layout::kBiasX] = "x_e";
  if (Layout::kBiasY >= 0) names[Layout::kBiasY] = "y_e";
  if (Layout::kVelocity >= 0) names[Layout::kVelocity] = "v";
  if (Layout::kYawRate >= 0) names[Layout::kYawRate] = "omega";
  return names;
}

}  // namespace state
}  // namespace fusion_core
