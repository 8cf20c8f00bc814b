#include "fusion_core/environment/local_map.h"

#include "fusion_core/environment/window_iterator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fusion_core::environment {

namespace {

// ln(lambda(occ)/lambda(free)) of the lambda message (A.14) for accumulated evidence l and CPT
// (hit, false alarm): lambda(x) = P(+|x) p + P(-|x) (1-p), p = sigma(l). Written with
// q = e^l so that p and 1-p need no division: lambda(x) ~ P(+|x) q + P(-|x).
inline float messageFor(float evidence, QuantizedReliability r) {
  const float q = std::exp(evidence);
  const float hit = r.hit * (1.0f / 255.0f);
  const float false_alarm = r.false_alarm * (1.0f / 255.0f);
  const float occupied = hit * q + (1.0f - hit);
  const float free = false_alarm * q + (1.0f - false_alarm);
  constexpr float kLimit = 40.0f;  // a certain CPT with saturated evidence: keep it finite
  if (!(occupied > 0.0f)) return free > 0.0f ? -kLimit : 0.0f;
  if (!(free > 0.0f)) return kLimit;
  return std::clamp(std::log(occupied / free), -kLimit, kLimit);
}

}  // namespace

void LocalMapParams::validate(const std::string& where) const {
  if (!(evidence_bound > 0.0f)) throw std::invalid_argument(where + "evidence_bound must be > 0");
  if (!(forgetting.time_constant > 0.0) || !(forgetting.period > 0.0) ||
      !std::isfinite(forgetting.period)) {
    throw std::invalid_argument(where +
                                "forgetting needs time_constant > 0 and a finite period > 0");
  }
  if (growth_chunk_cells <= 0 || growth_chunk_cells > 4096) {
    throw std::invalid_argument(where + "growth_chunk_cells must be in [1, 4096]");
  }
}

LocalMap::LocalMap(const GridGeometry& geometry, const LocalMapParams& params)
    : geometry_(geometry),
      params_(params),
      evidence_(params.growth_chunk_cells, kNeverObserved),
      reliability_(params.growth_chunk_cells, QuantizedReliability{}) {
  params_.validate("local map: ");
}

void LocalMap::growFor(const CellBox& box) {
  const CellBox before = evidence_.bounds();
  if (!evidence_.growToInclude(box)) return;
  reliability_.growToInclude(box);
  // Re-index the changed spans to the new rows.
  std::vector<RowSpan> spans(static_cast<std::size_t>(evidence_.bounds().height()));
  if (!before.empty()) {
    std::copy(spans_.begin(), spans_.end(),
              spans.begin() + (before.min.y - evidence_.bounds().min.y));
  }
  spans_.swap(spans);
}

void LocalMap::reserve(const CellBox& box) { growFor(box); }

void LocalMap::assimilate(CellIndex cell, float reading_log_ratio,
                          QuantizedReliability reliability) {
  if (!evidence_.contains(cell)) growFor(CellBox::of(cell, cell));
  accumulateStored(cell, reading_log_ratio, reliability);
}

bool LocalMap::assimilate(CellIndex cell, const Likelihood& reading,
                          const Reliability& reliability) {
  if (!isUsable(reading)) return false;
  if (!evidence_.contains(cell)) growFor(CellBox::of(cell, cell));
  float& e = evidence_[cell];
  e = accumulate(std::isnan(e) ? 0.0f : e, reading, params_.evidence_bound);
  reliability_[cell] = QuantizedReliability::from(reliability);
  markChanged(cell);
  return true;
}

ReadingStatus LocalMap::assimilate(SonarEvidence& evidence, const RangeReading& reading) {
  return evidence.forEachCell(geometry_, reading, [this](const CellEvidence& e) { assimilate(e); });
}

ScanOutcome LocalMap::assimilate(VisionScanEvidence& evidence, const RangeScan& scan) {
  return evidence.forEachCell(geometry_, scan, [this](const CellEvidence& e) { assimilate(e); });
}

void LocalMap::forget(double elapsed_seconds) {
  const CellBox observed = observedBox();
  if (!params_.forgetting.enabled() || !(elapsed_seconds > 0.0) || observed.empty()) return;
  const ForgettingMatrix m =
      params_.forgetting.perPeriod().repeated(elapsed_seconds / params_.forgetting.period);
  for (WindowIterator it(observed); !it.isPastEnd(); ++it) {
    float& e = evidence_[*it];
    if (!std::isnan(e)) e = forgetEvidence(e, m);
  }
  markChanged(observed.min);
  markChanged(observed.max);
  for (std::int32_t y = observed.min.y; y <= observed.max.y; ++y) {
    markChanged({observed.min.x, y});
    markChanged({observed.max.x, y});
  }
}

float LocalMap::messageLogRatio(CellIndex cell) const {
  const float* e = evidence_.find(cell);
  if (!e || std::isnan(*e)) return kNeverObserved;
  return messageFor(*e, reliability_[cell]);
}

MapPatch LocalMap::takeChanges() {
  MapPatch patch;
  takeChanges(patch);
  return patch;
}

void LocalMap::takeChanges(MapPatch& patch) {
  patch.box = changed_;
  patch.message_log_ratio.assign(static_cast<std::size_t>(changed_.cellCount()),
                                 MapPatch::kNoMessage);
  if (changed_.empty()) return;
  const std::size_t width = static_cast<std::size_t>(changed_.width());
  const std::int32_t first_row = evidence_.bounds().min.y;
  for (std::int32_t y = changed_.min.y; y <= changed_.max.y; ++y) {
    RowSpan& span = spans_[static_cast<std::size_t>(y - first_row)];
    if (span.min > span.max) continue;
    const std::size_t first = evidence_.offset({span.min, y});
    const float* e = evidence_.values().data() + first;
    const QuantizedReliability* r = reliability_.values().data() + first;
    float* out = patch.message_log_ratio.data() +
                 static_cast<std::size_t>(y - changed_.min.y) * width +
                 static_cast<std::size_t>(span.min - changed_.min.x);
    const std::size_t count = static_cast<std::size_t>(span.max - span.min + 1);
    for (std::size_t x = 0; x < count; ++x) {
      if (!std::isnan(e[x])) out[x] = messageFor(e[x], r[x]);
    }
    span = RowSpan{};
  }
  observed_.include(changed_);
  changed_ = CellBox{};
}

}  // namespace fusion_core::environment
