// The sensor node's local map (thesis 4.5.1 "sensor node", Ch. 5 nodoBayes): one per environment
// sensor (the whole sonar ring counts as one sensor). Per cell it keeps the sensor child node of
// the cell's Bayesian network (cell_belief.h): the accumulated evidence ln(Lambda(+)/Lambda(-)) as
// a float (NaN = never observed) and a reliability (CPT) quantised to 2 bytes: the one of the
// cell's last observation unless that would move the belief against the reading
// (keepsReadingDirection in cell_belief.h) — 6 bytes per cell. It assimilates evidence (A.21),
// applies the sensor's own forgetting factor for the elapsed time (4.25, sensor-information
// forgetting, 4.6.1.2) and reports the changed cells as a MapPatch of lambda-message log ratios for
// the global map.
#pragma once

#include "fusion_core/environment/cell_belief.h"
#include "fusion_core/environment/dense_grid.h"
#include "fusion_core/environment/forgetting.h"
#include "fusion_core/environment/map_patch.h"
#include "fusion_core/environment/reliability_lookup.h"
#include "fusion_core/environment/scan_evidence.h"
#include "fusion_core/environment/sonar_evidence.h"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace fusion_core::environment {

struct LocalMapParams {
  float evidence_bound = kDefaultEvidenceBound;  // |accumulated log ratio| clamp (cell_belief.h)
  // Forgetting of this sensor's information (forgetting.h; time constant inf = off, M_x = I).
  ForgettingFactor forgetting;
  int growth_chunk_cells = 64;  // storage grows in 64 x 64 cell chunks (6.4 m at 10 cm)
  // Cells with |index| > max_extent_cells are outside the map: readings reaching them are
  // rejected and counted (rejectedOutsideMap()). 10000 = +-1 km at 10 cm.
  std::int32_t max_extent_cells = 10000;

  void validate(const std::string& where = "") const;  // throws std::invalid_argument
};

class LocalMap {
 public:
  static constexpr float kNeverObserved = std::numeric_limits<float>::quiet_NaN();
  // Largest accumulated |log ratio| stored, whatever the configured bound (inf = Elfes mode).
  static constexpr float kMaxEvidence = 40.0f;

  LocalMap(const GridGeometry& geometry, const LocalMapParams& params);

  const GridGeometry& geometry() const { return geometry_; }
  const LocalMapParams& params() const { return params_; }

  // One cell: evidence += reading_log_ratio (clamped to the bound); the stored reliability becomes
  // `reliability` unless that would move the message against the reading (cell_belief.h).
  void assimilate(CellIndex cell, float reading_log_ratio, QuantizedReliability reliability);
  // One cell from a likelihood (cell_belief.h accumulate()); invalid likelihoods are ignored
  // and return false.
  bool assimilate(CellIndex cell, const Likelihood& reading, const Reliability& reliability);
  void assimilate(const CellEvidence& e) { assimilate(e.cell, e.log_ratio, e.reliability); }

  // A whole sonar reading / vision scan; the evidence builder counts rejections.
  ReadingStatus assimilate(SonarEvidence& evidence, const RangeReading& reading);
  ScanOutcome assimilate(VisionScanEvidence& evidence, const RangeScan& scan);

  // Sensor-information forgetting over `elapsed` seconds: the normalised accumulated lambda of
  // every observed cell moves toward (0.5, 0.5) by M_x^n, n = elapsed / period, M_x of (4.25) for
  // one period (ForgettingMatrix::repeated: the result does not depend on how often this is
  // called). No-op when forgetting is disabled or elapsed <= 0. Marks the observed cells changed.
  void forget(double elapsed_seconds);

  bool observed(CellIndex cell) const { return !std::isnan(evidence(cell)); }
  // Accumulated log ratio; kNeverObserved (NaN) for cells never observed.
  float evidence(CellIndex cell) const { return evidence_.get(cell); }
  Reliability reliability(CellIndex cell) const { return reliability_.get(cell).value(); }
  // ln(lambda(occ)/lambda(free)) of the cell's lambda message (A.14); NaN if never observed.
  float messageLogRatio(CellIndex cell) const;

  // Bounding box of the cells changed since the last takeChanges() / of all observed cells.
  const CellBox& changedBox() const { return changed_; }
  CellBox observedBox() const {
    CellBox box = observed_;
    box.include(changed_);
    return box;
  }
  // The lambda messages over changedBox(): cells changed since the last call carry their message,
  // the others NaN (no message: the global map keeps what it has). Clears the changes. Only the
  // changed span of each row is computed, so a sweep of distant cones costs what it changed.
  // The overload reuses the patch's buffer (no allocation once it is large enough).
  MapPatch takeChanges();
  void takeChanges(MapPatch& patch);

  const CellBox& bounds() const { return evidence_.bounds(); }
  std::size_t memoryBytes() const { return evidence_.memoryBytes() + reliability_.memoryBytes(); }

  // Readings / cells refused because they reach beyond max_extent_cells.
  std::uint64_t rejectedOutsideMap() const { return rejected_outside_; }

  // Reserves storage for a box (e.g. the expected workspace) so that no reading allocates.
  void reserve(const CellBox& box);

 private:
  void growFor(const CellBox& box);
  bool footprint(const CellBox& box);  // grows for a reading's cells; false beyond the extent
  FUSION_CORE_HOT void markChanged(CellIndex cell) {
    changed_.include(cell);
    RowSpan& span = spans_[static_cast<std::size_t>(cell.y - evidence_.bounds().min.y)];
    span.min = cell.x < span.min ? cell.x : span.min;
    span.max = cell.x > span.max ? cell.x : span.max;
  }
  // Accumulates one cell already inside the storage (the hot path of a reading); the stored CPT
  // follows keepsReadingDirection (cell_belief.h). Defined in local_map.cpp, its only user.
  void accumulateStored(CellIndex cell, float log_ratio, QuantizedReliability reliability);
  // The stored CPT of storage offset i after a reading moved its evidence before -> after.
  void updateReliability(std::size_t i, bool seen, float before, float after,
                         float reading_log_ratio, QuantizedReliability reliability);

  struct RowSpan {
    std::int32_t min = std::numeric_limits<std::int32_t>::max();
    std::int32_t max = std::numeric_limits<std::int32_t>::min();
  };

  GridGeometry geometry_;
  LocalMapParams params_;
  DenseGrid<float> evidence_;
  DenseGrid<QuantizedReliability> reliability_;
  CellBox changed_;
  CellBox observed_;  // observed cells, not counting those still in changed_
  std::vector<RowSpan> spans_;
  CellBox limit_;
  std::uint64_t rejected_outside_ = 0;  // per stored row: x range of the changed cells
};

}  // namespace fusion_core::environment
