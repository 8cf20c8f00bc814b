// What the sonar and vision evidence builders share: how a range along a bearing becomes per-cell
// evidence (thesis 4.4.2-4.4.3 split of the sensor model: the sensor's estimate -> likelihood
// lambda_ext; its confidence -> the CPT, here a ReliabilityLookup), the validation of ranges and
// the counts of rejected readings.
//
// Geometry along one bearing with measured range r and arc thickness t:
//   distance < r - t/2          free space     (free likelihood, e.g. (0.2, 0.7))
//   |distance - r| <= t/2       echo arc       (occupied likelihood, e.g. (0.7, 0.2))
//   distance > r + t/2          not observed
// A no-echo reading (+inf, or exactly max_range) observes free space up to max_range when
// no_echo_is_free, nothing otherwise. Ranges NaN, negative, below min_range (including -inf) or
// above max_range are rejected and counted (REP 117 meaning of +/-inf).
#pragma once

#include "fusion_core/environment/cell_belief.h"
#include "fusion_core/environment/grid_geometry.h"
#include "fusion_core/environment/reliability_lookup.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace fusion_core::environment {

enum class EvidenceKind : std::uint8_t { kFree = 0, kOccupied = 1 };

// One cell's evidence from one reading.
struct CellEvidence {
  CellIndex cell;
  EvidenceKind kind = EvidenceKind::kFree;
  float distance = 0.0f;        // m, sensor to cell centre
  float off_axis_angle = 0.0f;  // rad, from the sensor's axis
  float log_ratio = 0.0f;       // ln(lambda(+)/lambda(-)) of the reading's likelihood for the cell
  QuantizedReliability reliability;  // sensor model at (distance, off_axis_angle)
};

struct RangeEvidenceParams {
  Likelihood occupied{0.7, 0.2};  // echo arc (thesis 4.5.3 affirmative reading)
  Likelihood free{0.2, 0.7};      // free space before the echo (thesis 4.5.3 negative reading)
  double arc_thickness = 0.10;    // m (one 10 cm cell)
  bool no_echo_is_free = true;    // a reading without echo clears its cone up to max_range
  // false: only the echo arc is reported (thesis 4.7.2's "simplest sensor", histogram-grid
  // style, 4.4.2); no-echo readings then observe nothing.
  bool free_space = true;

  // Throws std::invalid_argument naming the field (non-positive or non-finite likelihoods,
  // negative arc thickness).
  void validate(const std::string& where = "") const;
};

enum class ReadingStatus : std::uint8_t {
  kAccepted,             // echo: free space and arc
  kNoEcho,               // no echo: free space only (or nothing if !no_echo_is_free)
  kRejectedNaN,          // NaN range
  kRejectedNegative,     // negative range
  kRejectedOutOfLimits,  // below min_range or above max_range (finite), or -inf
  kRejectedBadGeometry,  // non-finite pose, non-positive field of view, min/max range invalid
};

struct EvidenceCounters {
  std::uint64_t accepted = 0;
  std::uint64_t no_echo = 0;
  std::uint64_t rejected_nan = 0;
  std::uint64_t rejected_negative = 0;
  std::uint64_t rejected_out_of_limits = 0;
  std::uint64_t rejected_bad_geometry = 0;
  std::uint64_t cells = 0;  // cell evidences produced
  // Readings that reached past the reliability table (farther or wider than the model was
  // tabulated for): the table was rebuilt from the model to cover them (not clamped).
  std::uint64_t table_extensions = 0;

  std::uint64_t rejected() const {
    return rejected_nan + rejected_negative + rejected_out_of_limits + rejected_bad_geometry;
  }
  void count(ReadingStatus status);
};

// Makes `table` cover a reading reaching `reach` m at off-axis angles up to `max_angle` rad,
// extending it from its model if needed (counted in counters.table_extensions). False if it
// cannot (the reading is then rejected as bad geometry by the caller).
bool coverReading(ReliabilityLookup& table, EvidenceCounters& counters, double reach,
                  double max_angle);

// Classifies one range against [min_range, max_range] (see top of file). min/max must be valid.
ReadingStatus classifyRange(double range, double min_range, double max_range);

// ln(occupied/free) of a likelihood.
inline float logRatio(const Likelihood& l) {
  return static_cast<float>(std::log(l.occupied / l.free));
}

}  // namespace fusion_core::environment
