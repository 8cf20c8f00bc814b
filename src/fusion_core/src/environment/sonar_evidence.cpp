#include "fusion_core/environment/sonar_evidence.h"

#include <utility>

namespace fusion_core::environment {

SonarEvidence::SonarEvidence(const RangeEvidenceParams& params, ReliabilityLookup reliability)
    : params_(params), reliability_(std::move(reliability)) {
  params_.validate("sonar evidence: ");
  occupied_log_ratio_ = logRatio(params_.occupied);
  free_log_ratio_ = logRatio(params_.free);
}

std::vector<CellEvidence> SonarEvidence::cells(const GridGeometry& geometry,
                                               const RangeReading& reading, ReadingStatus* status) {
  std::vector<CellEvidence> out;
  const ReadingStatus s =
      forEachCell(geometry, reading, [&out](const CellEvidence& e) { out.push_back(e); });
  if (status) *status = s;
  return out;
}

}  // namespace fusion_core::environment
