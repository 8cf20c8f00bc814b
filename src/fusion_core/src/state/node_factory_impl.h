#pragma once
// makeNode's compile-time dispatch, instantiated once per exchanged layout in
// node_factory_{shared,common,velocity}.cpp (each instantiates a dozen filter types).

#include "fusion_core/state/local_filter_node.h"
#include "fusion_core/state/node_factory.h"

#include <type_traits>

namespace fusion_core {
namespace state {
namespace node_factory {

template <typename Layout, int K, typename Observation>
std::unique_ptr<FusionNode<K>> build(const NodeSpec& spec, const Observation& observation) {
  constexpr int N = Layout::kDim;
  constexpr int M = Observation::M;
  Eigen::Matrix<double, M, M> R = Eigen::Matrix<double, M, M>::Zero();
  for (int i = 0; i < M; ++i) R(i, i) = spec.variance.at(static_cast<std::size_t>(i));
  const ProcessModel<Layout> process(spec.process,
                                     diagonalFromNames<Layout>(spec.process_noise, 0.0));
  StateVector<N> x0 = StateVector<N>::Zero();
  x0.template head<3>() = spec.initial_pose;
  if constexpr (Layout::kCompassLag >= 0) x0(Layout::kCompassLag) = spec.initial_pose(2);
  StateMatrix<N> P0 = diagonalFromNames<Layout>(spec.initial_variance, spec.default_variance);
  P0.template topLeftCorner<3, 3>() = spec.initial_covariance;
  auto node = std::make_unique<LocalFilterNode<Layout, Observation, K>>(
      -1, spec.name, spec.options, process, observation, R, x0, P0);
  std::string why;
  if (!node->setCovariancePolicy(spec.covariance, &why)) throw ConfigError(spec.name + ": " + why);
  return node;
}

template <typename Layout, int K>
std::unique_ptr<FusionNode<K>> planarPose(const NodeSpec& spec, unsigned mask) {
  switch (mask) {
    case 1u:
      return build<Layout, K>(spec, PlanarPoseObservation<Layout, 1u>());
    case 2u:
      return build<Layout, K>(spec, PlanarPoseObservation<Layout, 2u>());
    case 3u:
      return build<Layout, K>(spec, PlanarPoseObservation<Layout, 3u>());
    case 4u:
      return build<Layout, K>(spec, PlanarPoseObservation<Layout, 4u>());
    case 5u:
      return build<Layout, K>(spec, PlanarPoseObservation<Layout, 5u>());
    case 6u:
      return build<Layout, K>(spec, PlanarPoseObservation<Layout, 6u>());
    case 7u:
      return build<Layout, K>(spec, PlanarPoseObservation<Layout, 7u>());
    default:
      throw ConfigError(spec.name +
                        ": planar pose components must be a non-empty subset of x, "
                        "y, yaw");
  }
}

// The node of spec.measurement for an exchange of K states: CompassL and OdometerL are the
// layouts of the thesis's compass and odometer nodes (void: the exchange has none), BaseL
// that of every other model.
template <int K, typename CompassL, typename BaseL, typename OdometerL>
std::unique_ptr<FusionNode<K>> make(const NodeSpec& spec) {
  checkNodeSpec(spec);
  const MeasurementSpec& m = spec.measurement;
  switch (m.kind) {
    case MeasurementKind::kPlanarPose:
      return planarPose<BaseL, K>(spec, m.components);
    case MeasurementKind::kYaw:
      return build<BaseL, K>(spec, YawObservation<BaseL>());
    case MeasurementKind::kGnssPosition: {
      EnuPositionObservation<BaseL> gnss;
      gnss.lever_arm = m.lever_arm;
      return build<BaseL, K>(spec, gnss);
    }
    case MeasurementKind::kBeaconRanges: {
      BeaconRangeObservation<BaseL> ranges;
      ranges.geometry = m.beacons;
      return build<BaseL, K>(spec, ranges);
    }
    case MeasurementKind::kCompass:
      if constexpr (!std::is_void_v<CompassL>) {
        return build<CompassL, K>(spec, CompassObservation<CompassL>());
      }
      break;
    case MeasurementKind::kOdometer:
      if constexpr (!std::is_void_v<OdometerL>) {
        return build<OdometerL, K>(spec, OdometerObservation<OdometerL>());
      }
      break;
    case MeasurementKind::kYawRate:
      if constexpr (BaseL::kYawRate >= 0) {
        return build<BaseL, K>(spec, YawRateObservation<BaseL>());
      }
      break;
    case MeasurementKind::kBodyVelocity:
      if constexpr (BaseL::kVelocity >= 0) {
        switch (m.components) {
          case kBodySpeed:
            return build<BaseL, K>(spec, BodyVelocityObservation<BaseL, kBodySpeed>());
          case kBodyYawRate:
            return build<BaseL, K>(spec, BodyVelocityObservation<BaseL, kBodyYawRate>());
          default:
            return build<BaseL, K>(spec, BodyVelocityObservation<BaseL, kBodySpeedAndYawRate>());
        }
      }
      break;
  }
  // checkNodeSpec refuses every other combination.
  throw ConfigError(spec.name + ": model " + measurementModelName(m) + " in layout " +
                    layoutName(spec.layout));
}

}  // namespace node_factory
}  // namespace state
}  // namespace fusion_core
