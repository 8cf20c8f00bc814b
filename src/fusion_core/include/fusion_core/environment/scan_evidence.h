// Vision evidence (thesis 4.7.3: stereo vision, 45 deg field of view per camera) as a "range scan":
// ranges at evenly spaced bearings, e.g. one row of a depth image converted as by
// depthimage_to_laserscan, or a sensor_msgs/LaserScan. The scan's fan is one ConeIterator; each
// cell belongs to the beam whose bearing is nearest to it (a sector of one angle_increment), and
// that beam's range classifies the cell exactly as a sonar reading does (range_evidence.h). Each
// cell is thus assimilated at most once per scan, however dense the beams. Reliability comes from
// the sensor model at the cell's distance and angle from the sensor's optical axis (pose yaw).
#pragma once

#include "fusion_core/environment/cone_iterator.h"
#include "fusion_core/environment/range_evidence.h"

#include <cstddef>
#include <vector>

namespace fusion_core::environment {

// Bearings are relative to the sensor's yaw: bearing_i = angle_min + i * angle_increment.
// The ranges are not copied (no allocation per scan): they must outlive the call.
struct RangeScan {
  SensorPose pose;
  double angle_min = 0.0;        // rad
  double angle_increment = 0.0;  // rad, non-zero (may be negative)
  const float* ranges = nullptr;
  std::size_t count = 0;
  double min_range = 0.30;  // m
  double max_range = 5.0;   // m
};

struct ScanOutcome {
  std::size_t beams_used = 0;      // echo or no-echo beams that produced evidence
  std::size_t beams_rejected = 0;  // counted per beam, by reason, in counters()
  bool rejected = false;           // whole scan rejected (bad pose, increment, limits)
};

class VisionScanEvidence {
 public:
  // Throws std::invalid_argument if params are invalid.
  VisionScanEvidence(const RangeEvidenceParams& params, ReliabilityLookup reliability);

  // Calls visit(const CellEvidence&) once per observed cell.
  template <typename Visit>
  ScanOutcome forEachCell(const GridGeometry& geometry, const RangeScan& scan, Visit&& visit) {
    return forEachCell(
        geometry, scan, [](const CellBox&) {}, visit);
  }
  // The same, calling footprint(const CellBox&) first with a box holding every visited cell.
  template <typename Footprint, typename Visit>
  ScanOutcome forEachCell(const GridGeometry& geometry, const RangeScan& scan,
                          Footprint&& footprint, Visit&& visit);

  std::vector<CellEvidence> cells(const GridGeometry& geometry, const RangeScan& scan,
                                  ScanOutcome* outcome = nullptr);

  const RangeEvidenceParams& params() const { return params_; }
  const EvidenceCounters& counters() const { return counters_; }
  void resetCounters() { counters_ = {}; }

 private:
  // Per beam: the distance below which cells are free and the reach of its arc (or -1: beam
  // observes nothing). Filled per scan into a reused buffer.
  struct Beam {
    float free_end;
    float reach;
    bool echo;
  };
  bool prepare(const RangeScan& scan, ScanOutcome& outcome, double& reach);

  RangeEvidenceParams params_;
  ReliabilityLookup reliability_;
  float occupied_log_ratio_;
  float free_log_ratio_;
  EvidenceCounters counters_;
  std::vector<Beam> beams_;
};

template <typename Footprint, typename Visit>
ScanOutcome VisionScanEvidence::forEachCell(const GridGeometry& geometry, const RangeScan& scan,
                                            Footprint&& footprint, Visit&& visit) {
  ScanOutcome outcome;
  double reach = 0.0;
  if (!prepare(scan, outcome, reach)) return outcome;
  const double increment = scan.angle_increment;
  const double half_span = 0.5 * std::fabs(increment) * static_cast<double>(scan.count);
  const double centre = scan.angle_min + 0.5 * increment * static_cast<double>(scan.count - 1);
  SensorPose apex = scan.pose;
  apex.yaw += centre;
  const float inverse_increment = static_cast<float>(1.0 / increment);
  const float first_offset = static_cast<float>(centre - scan.angle_min);  // cone angle -> bearing
  const float centre_f = static_cast<float>(centre);
  const int last = static_cast<int>(scan.count) - 1;
  CellEvidence e;
  std::uint64_t produced = 0;
  ConeIterator it(geometry, apex, half_span, reach);
  footprint(it.boundingBox());
  for (; !it.isPastEnd(); ++it) {
    const ConeCell& c = *it;
    int beam = static_cast<int>(std::lround((c.off_axis_angle + first_offset) * inverse_increment));
    beam = beam < 0 ? 0 : (beam > last ? last : beam);
    const Beam& b = beams_[static_cast<std::size_t>(beam)];
    if (c.distance > b.reach) continue;
    const bool free = b.echo ? c.distance < b.free_end : true;
    if (free && !params_.free_space) continue;
    const float axis_angle = c.off_axis_angle + centre_f;
    e.cell = c.index;
    e.kind = free ? EvidenceKind::kFree : EvidenceKind::kOccupied;
    e.log_ratio = free ? free_log_ratio_ : occupied_log_ratio_;
    e.distance = c.distance;
    e.off_axis_angle = axis_angle;
    e.reliability = reliability_.at(c.distance, axis_angle);
    visit(static_cast<const CellEvidence&>(e));
    ++produced;
  }
  counters_.cells += produced;
  return outcome;
}

}  // namespace fusion_core::environment
