#include "fusion_core/environment/range_evidence.h"

namespace fusion_core::environment {

namespace {
void checkLikelihood(const Likelihood& l, const std::string& name) {
  if (!(l.occupied > 0.0) || !(l.free > 0.0) || !std::isfinite(l.occupied) ||
      !std::isfinite(l.free)) {
    throw std::invalid_argument(name + " components must be positive and finite");
  }
}
}  // namespace

void RangeEvidenceParams::validate(const std::string& where) const {
  checkLikelihood(occupied, where + "occupied_likelihood");
  checkLikelihood(free, where + "free_likelihood");
  if (!(arc_thickness >= 0.0) || !std::isfinite(arc_thickness)) {
    throw std::invalid_argument(where + "arc_thickness must be >= 0 and finite");
  }
}

void EvidenceCounters::count(ReadingStatus status) {
  switch (status) {
    case ReadingStatus::kAccepted:
      ++accepted;
      break;
    case ReadingStatus::kNoEcho:
      ++no_echo;
      break;
    case ReadingStatus::kRejectedNaN:
      ++rejected_nan;
      break;
    case ReadingStatus::kRejectedNegative:
      ++rejected_negative;
      break;
    case ReadingStatus::kRejectedOutOfLimits:
      ++rejected_out_of_limits;
      break;
    case ReadingStatus::kRejectedBadGeometry:
      ++rejected_bad_geometry;
      break;
  }
}

bool coverReading(ReliabilityLookup& table, EvidenceCounters& counters, double reach,
                  double max_angle) {
  if (table.covers(reach, max_angle)) return true;
  if (!table.extendTo(reach, max_angle)) return false;
  ++counters.table_extensions;
  return true;
}

ReadingStatus classifyRange(double range, double min_range, double max_range) {
  if (std::isnan(range)) return ReadingStatus::kRejectedNaN;
  if (range == std::numeric_limits<double>::infinity() || range == max_range) {
    return ReadingStatus::kNoEcho;
  }
  if (range < 0.0 && std::isfinite(range)) return ReadingStatus::kRejectedNegative;
  if (!(range >= min_range && range < max_range)) return ReadingStatus::kRejectedOutOfLimits;
  return ReadingStatus::kAccepted;
}

}  // namespace fusion_core::environment
