#include "fusion_core/state/fusion_node.h"

namespace fusion_core {
namespace state {

const char* numericalFailureName(NumericalFailure failure) {
  switch (failure) {
    case NumericalFailure::kMeasurementNoise:
      return "measurement covariance R not positive definite";
    case NumericalFailure::kInnovationCovariance:
      return "innovation covariance S not positive definite";
    case NumericalFailure::kInformationMatrix:
      return "contribution information H Y H^T not positive definite";
    case NumericalFailure::kMarginalCovariance:
      return "exchanged-state covariance not positive definite";
    case NumericalFailure::kNonFiniteState:
      return "update gave a non-finite estimate (undone)";
    case NumericalFailure::kNone:
    default:
      return "none";
  }
}

}  // namespace state
}  // namespace fusion_core
