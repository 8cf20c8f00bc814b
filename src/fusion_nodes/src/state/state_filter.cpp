#include "fusion_nodes/state/state_filter.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <stdexcept>

#include "state_filter_impl.h"

namespace fusion_nodes {
namespace fc = fusion_core::state;

namespace {

const std::map<std::string, MeasurementModel>& modelNames() {
  static const std::map<std::string, MeasurementModel> names{
      {"compass", MeasurementModel::kCompass},
      {"yaw", MeasurementModel::kYaw},
      {"position", MeasurementModel::kPosition},
      {"pose", MeasurementModel::kPose},
      {"odometer", MeasurementModel::kOdometer},
      {"beacon_ranges", MeasurementModel::kBeaconRanges}};
  return names;
}

template <typename E>
std::string allowed(const std::map<std::string, E>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n.first;
  return s;
}

}  // namespace

MeasurementModel parseMeasurementModel(const std::string& name) {
  const auto it = modelNames().find(name);
  if (it == modelNames().end()) {
    throw std::invalid_argument("model '" + name + "' is not one of " + allowed(modelNames()));
  }
  return it->second;
}

ExchangedLayout parseExchangedLayout(const std::string& name) {
  static const std::map<std::string, ExchangedLayout> names{
      {"thesis_shared", ExchangedLayout::kThesisShared}, {"common", ExchangedLayout::kCommon}};
  const auto it = names.find(name);
  if (it == names.end()) {
    throw std::invalid_argument("layout '" + name + "' is not one of " + allowed(names));
  }
  return it->second;
}

const char* modelName(MeasurementModel model) {
  for (const auto& n : modelNames()) {
    if (n.second == model) return n.first.c_str();
  }
  return "unknown";
}

const char* layoutName(ExchangedLayout layout) {
  return layout == ExchangedLayout::kThesisShared ? "thesis_shared" : "common";
}

int measurementDim(MeasurementModel model) {
  switch (model) {
    case MeasurementModel::kCompass:
    case MeasurementModel::kYaw:
      return 1;
    case MeasurementModel::kPosition:
      return 2;
    case MeasurementModel::kPose:
    case MeasurementModel::kOdometer:
      return 3;
    case MeasurementModel::kBeaconRanges:
      return 4;
  }
  return 0;
}

void checkFilterSpec(const FilterSpec& spec) {
  const std::size_t m = static_cast<std::size_t>(measurementDim(spec.model));
  if (spec.measurement_variance.size() != m) {
    throw std::invalid_argument("measurement_variance of model " +
                                std::string(modelName(spec.model)) + " needs " + std::to_string(m) +
                                " values, got " + std::to_string(spec.measurement_variance.size()));
  }
  for (double v : spec.measurement_variance) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument("measurement_variance values must be positive and finite");
    }
  }
  for (const auto& q : spec.process_noise) {
    if (!(q.second >= 0.0) || !std::isfinite(q.second)) {
      throw std::invalid_argument("process_noise " + q.first + " must be zero or positive");
    }
  }
  if (!spec.initial_pose.allFinite() || !covarianceHealthy(spec.initial_covariance) ||
      !(spec.augmented_variance > 0.0) || !std::isfinite(spec.augmented_variance)) {
    throw std::invalid_argument(
        "the initial pose must be finite and its covariance positive definite");
  }
}

std::unique_ptr<StateFilter> makeStateFilter(const FilterSpec& spec) {
  checkFilterSpec(spec);
  return spec.layout == ExchangedLayout::kThesisShared ? makeThesisSharedFilter(spec)
                                                       : makeCommonFilter(spec);
}

bool covarianceHealthy(const Eigen::MatrixXd& P) {
  if (P.rows() != P.cols() || P.rows() == 0 || !P.allFinite()) return false;
  if (!P.isApprox(P.transpose(), 1e-9)) return false;
  return Eigen::LLT<Eigen::MatrixXd>(P).info() == Eigen::Success;
}

}  // namespace fusion_nodes
