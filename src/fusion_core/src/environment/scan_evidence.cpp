#include "fusion_core/environment/scan_evidence.h"

#include <utility>

namespace fusion_core::environment {

VisionScanEvidence::VisionScanEvidence(const RangeEvidenceParams& params,
                                       ReliabilityLookup reliability)
    : params_(params), reliability_(std::move(reliability)) {
  params_.validate("vision evidence: ");
  occupied_log_ratio_ = logRatio(params_.occupied);
  free_log_ratio_ = logRatio(params_.free);
}

bool VisionScanEvidence::prepare(const RangeScan& scan, ScanOutcome& outcome, double& reach) {
  const double span = std::fabs(scan.angle_increment) * static_cast<double>(scan.count);
  const bool geometry_ok = scan.pose.finite() && scan.ranges != nullptr && scan.count > 0 &&
                           std::isfinite(scan.angle_min) && std::isfinite(scan.angle_increment) &&
                           scan.angle_increment != 0.0 && span <= 2.0 * M_PI &&
                           scan.min_range >= 0.0 && std::isfinite(scan.max_range) &&
                           scan.max_range > scan.min_range;
  const double centre = scan.angle_min + 0.5 * scan.angle_increment * (scan.count - 1.0);
  if (!geometry_ok ||
      !coverReading(reliability_, counters_, scan.max_range + 0.5 * params_.arc_thickness,
                    std::fabs(centre) + 0.5 * span)) {
    counters_.count(ReadingStatus::kRejectedBadGeometry);
    outcome.rejected = true;
    return false;
  }
  beams_.resize(scan.count);  // grows once to the scan width, then reused
  const float half_thickness = static_cast<float>(0.5 * params_.arc_thickness);
  reach = 0.0;
  for (std::size_t i = 0; i < scan.count; ++i) {
    const double range = scan.ranges[i];
    const ReadingStatus status = classifyRange(range, scan.min_range, scan.max_range);
    counters_.count(status);
    Beam& beam = beams_[i];
    beam = {0.0f, -1.0f, false};
    if (status == ReadingStatus::kAccepted) {
      beam = {static_cast<float>(range) - half_thickness,
              static_cast<float>(range) + half_thickness, true};
    } else if (status == ReadingStatus::kNoEcho && params_.no_echo_is_free && params_.free_space) {
      beam = {static_cast<float>(scan.max_range), static_cast<float>(scan.max_range), false};
    }
    if (beam.reach >= 0.0f) {
      ++outcome.beams_used;
      reach = std::max(reach, static_cast<double>(beam.reach));
    } else if (status != ReadingStatus::kNoEcho) {
      ++outcome.beams_rejected;
    }
  }
  return outcome.beams_used > 0 && reach > 0.0;
}

std::vector<CellEvidence> VisionScanEvidence::cells(const GridGeometry& geometry,
                                                    const RangeScan& scan, ScanOutcome* outcome) {
  std::vector<CellEvidence> out;
  const ScanOutcome o =
      forEachCell(geometry, scan, [&out](const CellEvidence& e) { out.push_back(e); });
  if (outcome) *outcome = o;
  return out;
}

}  // namespace fusion_core::environment
