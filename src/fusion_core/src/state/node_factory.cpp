#include "fusion_core/state/node_factory.h"

#include "fusion_core/state/local_filter_node.h"

#include <limits>
#include <vector>

namespace fusion_core {
namespace state {

namespace {

// Component indices (into the full model's variance list) selected by a mask of `bits` bits.
std::vector<int> components(unsigned mask, int bits) {
  std::vector<int> out;
  for (int i = 0; i < bits; ++i) {
    if (mask & (1u << i)) out.push_back(i);
  }
  return out;
}

MeasurementVector pick(const std::vector<double>& values, const std::vector<int>& rows) {
  MeasurementVector v;
  if (values.empty()) return v;
  v.resize(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    v(static_cast<Eigen::Index>(i)) = values.at(rows[i]);
  return v;
}

template <typename Layout, typename Observation>
std::unique_ptr<FusionNode<Layout::kDim>> build(const StateFusionConfig& config,
                                                const std::string& name,
                                                const Observation& observation,
                                                MeasurementKind kind,
                                                const std::vector<int>& rows) {
  constexpr int N = Layout::kDim;
  constexpr int M = Observation::M;
  const RobotFilterConfig& robot = config.robot;
  const auto found = robot.measurements.find(kind);
  if (found == robot.measurements.end()) {
    throw ConfigError(name + ": no robot.measurements." + measurementKindName(kind));
  }
  const MeasurementNoiseConfig& noise = found->second;
  Eigen::Matrix<double, M, M> R = Eigen::Matrix<double, M, M>::Zero();
  for (int i = 0; i < M; ++i) R(i, i) = noise.variance.at(rows[i]);
  const ProcessModel<Layout> process(robot.process,
                                     diagonalFromNames<Layout>(robot.process_noise_density, 0.0));
  auto node = std::make_unique<LocalFilterNode<Layout, Observation, N>>(
      -1, name, config.node, process, observation, R, StateVector<N>::Zero(),
      diagonalFromNames<Layout>(robot.initial_variance, 1.0));
  CovariancePolicy policy;
  policy.source = noise.source;
  policy.override_variance = pick(noise.override_variance, rows);
  policy.floor_variance = pick(noise.floor_variance, rows);
  std::string why;
  if (!node->setCovariancePolicy(policy, &why)) throw ConfigError(name + ": " + why);
  return node;
}

template <typename Layout, unsigned Mask>
std::unique_ptr<FusionNode<Layout::kDim>> pose(const StateFusionConfig& config,
                                               const std::string& name) {
  return build<Layout>(config, name, PlanarPoseObservation<Layout, Mask>(),
                       MeasurementKind::kPlanarPose, components(Mask, 3));
}

template <typename Layout>
std::unique_ptr<FusionNode<Layout::kDim>> make(const StateFusionConfig& config,
                                               const std::string& name,
                                               const MeasurementSpec& spec) {
  switch (spec.kind) {
    case MeasurementKind::kPlanarPose:
      switch (spec.components) {
        case 1u:
          return pose<Layout, 1u>(config, name);
        case 2u:
          return pose<Layout, 2u>(config, name);
        case 3u:
          return pose<Layout, 3u>(config, name);
        case 4u:
          return pose<Layout, 4u>(config, name);
        case 5u:
          return pose<Layout, 5u>(config, name);
        case 6u:
          return pose<Layout, 6u>(config, name);
        case 7u:
          return pose<Layout, 7u>(config, name);
        default:
          throw ConfigError(name +
                            ": planar pose components must be a non-empty subset of x, y, yaw");
      }
    case MeasurementKind::kYaw:
      return build<Layout>(config, name, YawObservation<Layout>(), spec.kind, {0});
    case MeasurementKind::kGnssPosition: {
      EnuPositionObservation<Layout> gnss;
      gnss.lever_arm = spec.lever_arm;
      if (!spec.lever_arm.allFinite()) throw ConfigError(name + ": GNSS lever arm not finite");
      return build<Layout>(config, name, gnss, spec.kind, {0, 1});
    }
    case MeasurementKind::kYawRate:
    case MeasurementKind::kBodyVelocity:
      if constexpr (Layout::kVelocity >= 0) {
        if (spec.kind == MeasurementKind::kYawRate) {
          return build<Layout>(config, name, YawRateObservation<Layout>(), spec.kind, {0});
        }
        switch (spec.components) {
          case 1u:
            return build<Layout>(config, name, BodyVelocityObservation<Layout, kBodySpeed>(),
                                 spec.kind, {0});
          case 2u:
            return build<Layout>(config, name, BodyVelocityObservation<Layout, kBodyYawRate>(),
                                 spec.kind, {1});
          case 3u:
            return build<Layout>(config, name,
                                 BodyVelocityObservation<Layout, kBodySpeedAndYawRate>(), spec.kind,
                                 {0, 1});
          default:
            throw ConfigError(name + ": body velocity components must be speed and/or yaw rate");
        }
      } else {
        throw ConfigError(name + ": " + measurementKindName(spec.kind) +
                          " is not a state of the unicycle layout; feed it as the control input "
                          "(addControl) or use robot.state_layout: velocity");
      }
  }
  throw ConfigError(name + ": unknown measurement model");
}

}  // namespace

int measurementDim(const MeasurementSpec& spec) {
  switch (spec.kind) {
    case MeasurementKind::kPlanarPose:
      return spec.components >= 1u && spec.components <= 7u ? countBits(spec.components) : 0;
    case MeasurementKind::kBodyVelocity:
      return spec.components >= 1u && spec.components <= 3u ? countBits(spec.components) : 0;
    case MeasurementKind::kGnssPosition:
      return 2;
    default:
      return 1;
  }
}

std::unique_ptr<FusionNode<3>> makeUnicycleNode(const StateFusionConfig& config,
                                                const std::string& name,
                                                const MeasurementSpec& spec) {
  return make<CommonLayout>(config, name, spec);
}

std::unique_ptr<FusionNode<5>> makeVelocityNode(const StateFusionConfig& config,
                                                const std::string& name,
                                                const MeasurementSpec& spec) {
  return make<VelocityLayout>(config, name, spec);
}

bool gnssReading(LocalEnuFrame& frame, const GeodeticPoint& fix, const double* enu_covariance,
                 SensorReading& out) {
  Eigen::Vector3d enu;
  if (!frame.toEnu(fix, enu)) return false;
  out.z.resize(2);
  out.z << enu.x(), enu.y();
  if (enu_covariance == nullptr) {
    out.R.resize(0, 0);
    return true;
  }
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> C(enu_covariance);
  if (!C.allFinite()) return false;
  out.R = C.topLeftCorner<2, 2>();
  return true;
}

}  // namespace state
}  // namespace fusion_core
