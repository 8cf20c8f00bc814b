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
  if (std::isnan(forgetting_time_constant)) {
    throw std::invalid_argument(where + "forgetting_time_constant must not be NaN");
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
  evidence_.growToInclude(box);
  reliability_.growToInclude(box);
}

void LocalMap::reserve(const CellBox& box) { growFor(box); }

void LocalMap::assimilate(CellIndex cell, float reading_log_ratio,
                          QuantizedReliability reliability) {
  if (!evidence_.contains(cell)) growFor(CellBox::of(cell, cell));
  const std::size_t i = evidence_.offset(cell);
  float& e = evidence_.values()[i];
  const float previous = std::isnan(e) ? 0.0f : e;
  e = std::clamp(previous + reading_log_ratio, -params_.evidence_bound, params_.evidence_bound);
  reliability_.values()[i] = reliability;
  changed_.include(cell);
  observed_.include(cell);
}

bool LocalMap::assimilate(CellIndex cell, const Likelihood& reading,
                          const Reliability& reliability) {
  if (!(reading.occupied > 0.0) || !(reading.free > 0.0) || !std::isfinite(reading.occupied) ||
      !std::isfinite(reading.free)) {
    return false;
  }
  assimilate(cell, logRatio(reading), QuantizedReliability::from(reliability));
  return true;
}

ReadingStatus LocalMap::assimilate(SonarEvidence& evidence, const RangeReading& reading) {
  return evidence.forEachCell(geometry_, reading, [this](const CellEvidence& e) { assimilate(e); });
}

ScanOutcome LocalMap::assimilate(VisionScanEvidence& evidence, const RangeScan& scan) {
  return evidence.forEachCell(geometry_, scan, [this](const CellEvidence& e) { assimilate(e); });
}

void LocalMap::forget(double elapsed_seconds) {
  const double tau = params_.forgetting_time_constant;
  if (!(tau > 0.0) || !std::isfinite(tau) || !(elapsed_seconds > 0.0) || observed_.empty()) {
    return;
  }
  // M_x = [[a, 1-a], [1-a, a]] on the normalised (p, 1-p): p - 1/2 shrinks by c = 2a - 1, i.e.
  // tanh(l'/2) = c tanh(l/2).
  const float c = static_cast<float>(2.0 * std::exp(-elapsed_seconds / tau) - 1.0);
  for (WindowIterator it(observed_); !it.isPastEnd(); ++it) {
    float& e = evidence_[*it];
    if (std::isnan(e)) continue;
    e = 2.0f * std::atanh(c * std::tanh(0.5f * e));
  }
  changed_.include(observed_);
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
  patch.message_log_ratio.resize(static_cast<std::size_t>(changed_.cellCount()));
  if (!changed_.empty()) {
    const std::size_t width = static_cast<std::size_t>(changed_.width());
    for (std::int32_t y = changed_.min.y; y <= changed_.max.y; ++y) {
      const std::size_t first = evidence_.offset({changed_.min.x, y});
      const float* e = evidence_.values().data() + first;
      const QuantizedReliability* r = reliability_.values().data() + first;
      float* out = patch.message_log_ratio.data() + (y - changed_.min.y) * width;
      for (std::size_t x = 0; x < width; ++x) {
        out[x] = std::isnan(e[x]) ? MapPatch::kNoMessage : messageFor(e[x], r[x]);
      }
    }
  }
  changed_ = CellBox{};
}

}  // namespace fusion_core::environment
