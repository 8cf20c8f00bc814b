#include "fusion_core/state/node_factory.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <utility>
#include <vector>

namespace fusion_core {
namespace state {

namespace {

struct NamedModel {
  const char* name;
  MeasurementKind kind;
  unsigned components;
};

constexpr NamedModel kModels[] = {
    {"compass", MeasurementKind::kCompass, 0u},
    {"yaw", MeasurementKind::kYaw, 0u},
    {"position", MeasurementKind::kPlanarPose, kPoseX | kPoseY},
    {"pose", MeasurementKind::kPlanarPose, kPoseXYYaw},
    {"odometer", MeasurementKind::kOdometer, 0u},
    {"beacon_ranges", MeasurementKind::kBeaconRanges, 0u},
    {"yaw_rate", MeasurementKind::kYawRate, 0u},
    {"speed", MeasurementKind::kBodyVelocity, kBodySpeed},
    {"body_velocity", MeasurementKind::kBodyVelocity, kBodySpeedAndYawRate},
    {"gnss", MeasurementKind::kGnssPosition, 0u},
};

bool hasComponents(MeasurementKind kind) {
  return kind == MeasurementKind::kPlanarPose || kind == MeasurementKind::kBodyVelocity;
}

std::string allowedModels() {
  std::string s;
  for (const NamedModel& m : kModels) s += (s.empty() ? "" : ", ") + std::string(m.name);
  return s;
}

bool finitePositive(double v) { return v > 0.0 && std::isfinite(v); }

// Indices into the full model's variance list of the components a mask of `bits` bits selects.
std::vector<std::size_t> components(unsigned mask, int bits) {
  std::vector<std::size_t> out;
  for (int i = 0; i < bits; ++i) {
    if (mask & (1u << i)) out.push_back(static_cast<std::size_t>(i));
  }
  return out;
}

template <typename Values>
Values pick(const std::vector<double>& values, const std::vector<std::size_t>& rows) {
  Values v;
  if (values.empty()) return v;
  v.resize(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    v[static_cast<Eigen::Index>(i)] = values.at(rows[i]);
  return v;
}

}  // namespace

MeasurementSpec parseMeasurementModel(const std::string& name) {
  for (const NamedModel& m : kModels) {
    if (name == m.name) {
      MeasurementSpec spec;
      spec.kind = m.kind;
      spec.components = m.components;
      return spec;
    }
  }
  throw ConfigError("model '" + name + "' is not one of " + allowedModels());
}

std::string measurementModelName(const MeasurementSpec& spec) {
  for (const NamedModel& m : kModels) {
    if (spec.kind == m.kind && (!hasComponents(m.kind) || spec.components == m.components)) {
      return m.name;
    }
  }
  return std::string(measurementKindName(spec.kind)) + "[" + std::to_string(spec.components) + "]";
}

int measurementDim(const MeasurementSpec& spec) {
  switch (spec.kind) {
    case MeasurementKind::kPlanarPose:
      return spec.components >= 1u && spec.components <= kPoseXYYaw ? countBits(spec.components)
                                                                    : 0;
    case MeasurementKind::kBodyVelocity:
      return spec.components >= 1u && spec.components <= kBodySpeedAndYawRate
                 ? countBits(spec.components)
                 : 0;
    case MeasurementKind::kGnssPosition:
      return 2;
    case MeasurementKind::kOdometer:
      return 3;
    case MeasurementKind::kBeaconRanges:
      return 4;
    case MeasurementKind::kYaw:
    case MeasurementKind::kYawRate:
    case MeasurementKind::kCompass:
      return 1;
  }
  return 0;
}

LayoutId parseExchangedLayout(const std::string& name) {
  if (name == "thesis_shared") return LayoutId::kThesisShared;
  if (name == "common" || name == "unicycle") return LayoutId::kCommon;
  if (name == "velocity") return LayoutId::kVelocity;
  throw ConfigError("layout '" + name +
                    "' is not one of thesis_shared, common (unicycle), velocity");
}

int exchangedDim(LayoutId layout) {
  switch (layout) {
    case LayoutId::kThesisShared:
      return 6;
    case LayoutId::kCommon:
      return 3;
    case LayoutId::kVelocity:
      return 5;
    default:
      return 0;
  }
}

void checkNodeSpec(const NodeSpec& spec) {
  const std::string& who = spec.name;
  const MeasurementSpec& m = spec.measurement;
  const int dim = measurementDim(m);
  if (dim == 0) {
    throw ConfigError(who + ": " + measurementKindName(m.kind) + " components " +
                      std::to_string(m.components) + " select nothing it measures");
  }
  if (exchangedDim(spec.layout) == 0) {
    throw ConfigError(who + ": layout " + layoutName(spec.layout) + " is not an exchanged layout");
  }
  const bool velocity = spec.layout == LayoutId::kVelocity;
  const bool rate = m.kind == MeasurementKind::kYawRate || m.kind == MeasurementKind::kBodyVelocity;
  if (rate && !velocity) {
    throw ConfigError(who + ": " + measurementModelName(m) + " is not a state of layout " +
                      layoutName(spec.layout) +
                      "; feed it as the control input or use layout velocity");
  }
  if (velocity && (m.kind == MeasurementKind::kCompass || m.kind == MeasurementKind::kOdometer)) {
    throw ConfigError(who + ": the thesis's " + measurementModelName(m) +
                      " model (with its augmented states) needs layout thesis_shared or common");
  }
  if (spec.variance.size() != static_cast<std::size_t>(dim)) {
    throw ConfigError(who + ": measurement variance of model " + measurementModelName(m) +
                      " needs " + std::to_string(dim) + " values, got " +
                      std::to_string(spec.variance.size()));
  }
  for (double v : spec.variance) {
    if (!finitePositive(v)) throw ConfigError(who + ": measurement variances must be > 0");
  }
  const std::string policy = checkCovariancePolicy(spec.covariance, dim);
  if (!policy.empty()) throw ConfigError(who + ": " + policy);
  for (const auto& q : spec.process_noise) {
    if (!(q.second >= 0.0) || !std::isfinite(q.second)) {
      throw ConfigError(who + ": process noise of " + q.first + " must be >= 0");
    }
  }
  for (const auto& p : spec.initial_variance) {
    if (!finitePositive(p.second)) {
      throw ConfigError(who + ": initial variance of " + p.first + " must be > 0");
    }
  }
  const Eigen::Matrix3d& P = spec.initial_covariance;
  if (!spec.initial_pose.allFinite() || !finitePositive(spec.default_variance) || !P.allFinite() ||
      !P.isApprox(P.transpose(), 1e-9) || Eigen::LLT<Eigen::Matrix3d>(P).info() != Eigen::Success) {
    throw ConfigError(who +
                      ": the initial pose must be finite and its covariance positive "
                      "definite");
  }
  if (m.kind == MeasurementKind::kGnssPosition && !m.lever_arm.allFinite()) {
    throw ConfigError(who + ": GNSS lever arm not finite");
  }
}

NodeSpec robotNodeSpec(const StateFusionConfig& config, const std::string& name,
                       const MeasurementSpec& measurement) {
  const RobotFilterConfig& robot = config.robot;
  const auto found = robot.measurements.find(measurement.kind);
  if (found == robot.measurements.end()) {
    throw ConfigError(name + ": no robot.measurements." + measurementKindName(measurement.kind));
  }
  const MeasurementNoiseConfig& noise = found->second;
  std::vector<std::size_t> rows{0};
  if (measurement.kind == MeasurementKind::kPlanarPose)
    rows = components(measurement.components, 3);
  if (measurement.kind == MeasurementKind::kBodyVelocity) {
    rows = components(measurement.components, 2);
  }
  if (measurement.kind == MeasurementKind::kGnssPosition) rows = {0, 1};
  NodeSpec spec;
  spec.name = name;
  spec.layout =
      robot.layout == StateLayoutChoice::kVelocity ? LayoutId::kVelocity : LayoutId::kCommon;
  spec.measurement = measurement;
  spec.process = robot.process;
  spec.options = config.node;
  spec.process_noise = robot.process_noise_density;
  for (std::size_t r : rows) {
    if (r < noise.variance.size()) spec.variance.push_back(noise.variance[r]);
  }
  spec.covariance.source = noise.source;
  spec.covariance.override_variance = pick<MeasurementVector>(noise.override_variance, rows);
  spec.covariance.floor_variance = pick<MeasurementVector>(noise.floor_variance, rows);
  spec.initial_variance = robot.initial_variance;
  spec.default_variance = 1.0;
  const char* pose_states[] = {"x", "y", "theta"};
  for (int i = 0; i < 3; ++i) {
    const auto v = robot.initial_variance.find(pose_states[i]);
    spec.initial_covariance(i, i) = v == robot.initial_variance.end() ? 1.0 : v->second;
  }
  return spec;
}

std::unique_ptr<FusionNode<3>> makeUnicycleNode(const StateFusionConfig& config,
                                                const std::string& name,
                                                const MeasurementSpec& spec) {
  NodeSpec node = robotNodeSpec(config, name, spec);
  node.layout = LayoutId::kCommon;
  return makeNode<3>(node);
}

std::unique_ptr<FusionNode<5>> makeVelocityNode(const StateFusionConfig& config,
                                                const std::string& name,
                                                const MeasurementSpec& spec) {
  NodeSpec node = robotNodeSpec(config, name, spec);
  node.layout = LayoutId::kVelocity;
  return makeNode<5>(node);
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
