// Sonar evidence (thesis 4.4.3, 4.7): one range reading of an ultrasonic sensor with a conical
// beam -> per-cell evidence over the cone (ConeIterator): an occupied arc at the measured range and
// free space inside the cone before it. The reliability of each cell comes from the sensor model
// at that cell's distance and off-axis angle (its table is extended, once, for a reading wider
// or longer than it was built for). No allocation per reading otherwise.
#pragma once

#include "fusion_core/environment/cone_iterator.h"
#include "fusion_core/environment/range_evidence.h"

#include <vector>

namespace fusion_core::environment {

// One reading, as in sensor_msgs/Range (field of view = full cone aperture, rad).
struct RangeReading {
  double range = 0.0;                          // m; +inf = no echo
  double field_of_view = 25.0 * M_PI / 180.0;  // thesis-era Polaroid sonar, full aperture
  double min_range = 0.30;                     // m (thesis App. C: 30 cm to 5 m)
  double max_range = 5.0;                      // m
  SensorPose pose;                             // sensor in the map frame
};

class SonarEvidence {
 public:
  // Throws std::invalid_argument if params are invalid.
  SonarEvidence(const RangeEvidenceParams& params, ReliabilityLookup reliability);

  // Calls visit(const CellEvidence&) once per cell the reading observes; counts the reading.
  // Returns the reading's status; rejected readings visit nothing.
  template <typename Visit>
  ReadingStatus forEachCell(const GridGeometry& geometry, const RangeReading& reading,
                            Visit&& visit) {
    return forEachCell(
        geometry, reading, [](const CellBox&) {}, visit);
  }
  // The same, calling footprint(const CellBox&) first with a box holding every cell to be visited
  // (lets a map grow its storage once per reading).
  template <typename Footprint, typename Visit>
  ReadingStatus forEachCell(const GridGeometry& geometry, const RangeReading& reading,
                            Footprint&& footprint, Visit&& visit);

  // Convenience for tests and tools (allocates).
  std::vector<CellEvidence> cells(const GridGeometry& geometry, const RangeReading& reading,
                                  ReadingStatus* status = nullptr);

  const RangeEvidenceParams& params() const { return params_; }
  const ReliabilityLookup& reliability() const { return reliability_; }
  const EvidenceCounters& counters() const { return counters_; }
  void resetCounters() { counters_ = {}; }

 private:
  RangeEvidenceParams params_;
  ReliabilityLookup reliability_;
  float occupied_log_ratio_;
  float free_log_ratio_;
  EvidenceCounters counters_;
};

template <typename Footprint, typename Visit>
ReadingStatus SonarEvidence::forEachCell(const GridGeometry& geometry, const RangeReading& reading,
                                         Footprint&& footprint, Visit&& visit) {
  ReadingStatus status = ReadingStatus::kRejectedBadGeometry;
  const bool geometry_ok = reading.pose.finite() && reading.field_of_view > 0.0 &&
                           reading.field_of_view <= 2.0 * M_PI && reading.min_range >= 0.0 &&
                           std::isfinite(reading.max_range) &&
                           reading.max_range > reading.min_range;
  if (geometry_ok) status = classifyRange(reading.range, reading.min_range, reading.max_range);
  if ((status == ReadingStatus::kAccepted || status == ReadingStatus::kNoEcho) &&
      !coverReading(reliability_, counters_, reading.max_range + 0.5 * params_.arc_thickness,
                    0.5 * reading.field_of_view)) {
    status = ReadingStatus::kRejectedBadGeometry;  // beyond what a table can hold
  }
  counters_.count(status);
  if (status != ReadingStatus::kAccepted && status != ReadingStatus::kNoEcho) return status;
  if (status == ReadingStatus::kNoEcho && !(params_.no_echo_is_free && params_.free_space)) {
    return status;
  }

  const bool echo = status == ReadingStatus::kAccepted;
  const double half_thickness = 0.5 * params_.arc_thickness;
  // Free below free_end, arc up to reach (strict / inclusive as documented in range_evidence.h).
  const float free_end =
      static_cast<float>(echo ? reading.range - half_thickness : reading.max_range);
  const float reach = static_cast<float>(echo ? reading.range + half_thickness : reading.max_range);
  CellEvidence e;
  std::uint64_t produced = 0;
  ConeIterator it(geometry, reading.pose, 0.5 * reading.field_of_view, reach);
  footprint(it.boundingBox());
  for (; !it.isPastEnd(); ++it) {
    const ConeCell& c = *it;
    const bool free = echo ? c.distance < free_end : c.distance <= free_end;
    if (free && !params_.free_space) continue;
    e.cell = c.index;
    e.kind = free ? EvidenceKind::kFree : EvidenceKind::kOccupied;
    e.log_ratio = free ? free_log_ratio_ : occupied_log_ratio_;
    e.distance = c.distance;
    e.off_axis_angle = c.off_axis_angle;
    e.reliability = reliability_.at(c.distance, c.off_axis_angle);
    visit(static_cast<const CellEvidence&>(e));
    ++produced;
  }
  counters_.cells += produced;
  return status;
}

}  // namespace fusion_core::environment
