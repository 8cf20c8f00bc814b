#include "fusion_core/environment/local_map.h"

#include "fusion_core/environment/window_iterator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace fusion_core::environment {

namespace {

// The message is computed for every changed cell of a patch: branch-free float approximations
// of exp and ln (relative error < 2e-7 and < 1e-6) keep that loop vectorisable; glibc's expf and
// logf were a third of a fused sonar sweep.

// e^x for |x| <= 87: x log2(e) = n + f, |f| <= 1/2, 2^f by its degree-6 Taylor polynomial.
FUSION_CORE_HOT float fastExp(float x) {
  const float y = x * 1.44269504f;
  // Round to nearest by the 1.5 * 2^23 trick: x86-64's baseline (SSE2) has no roundss, and
  // std::nearbyint would be a library call.
  const float n = (y + 12582912.0f) - 12582912.0f;
  const float f = (y - n) * 0.69314718f;  // e^f = 2^(y - n)
  const float p =
      1.0f +
      f * (1.0f + f * (0.5f + f * (0.16666667f +
                                   f * (0.041666668f + f * (0.008333334f + f * 0.0013888889f)))));
  const std::int32_t bits = (static_cast<std::int32_t>(n) + 127) << 23;
  float scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}

// ln x for a positive normal float: x = m 2^e, m in [sqrt(1/2), sqrt(2)), ln m = 2 atanh(z),
// z = (m-1)/(m+1) <= 0.172, four series terms.
FUSION_CORE_HOT float fastLog(float x) {
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  // Shift the mantissa range to [sqrt(1/2), sqrt(2)) by biasing with the bits of sqrt(1/2).
  const std::uint32_t shifted = bits - 0x3f3504f3u;
  const std::int32_t exponent = static_cast<std::int32_t>(shifted) >> 23;
  const std::uint32_t mantissa = (shifted & 0x007fffffu) + 0x3f3504f3u;
  float m;
  std::memcpy(&m, &mantissa, sizeof m);
  const float z = (m - 1.0f) / (m + 1.0f);
  const float z2 = z * z;
  const float series = z * (2.0f + z2 * (0.66666667f + z2 * (0.4f + z2 * 0.28571429f)));
  return series + static_cast<float>(exponent) * 0.69314718f;
}

// ln(lambda(occ)/lambda(free)) of the lambda message (A.14) for accumulated evidence l and CPT
// (hit, false alarm): lambda(x) = P(+|x) p + P(-|x) (1-p), p = sigma(l). Written with
// q = e^l so that p and 1-p need no division: lambda(x) ~ P(+|x) q + P(-|x). The evidence is
// bounded by kMaxEvidence, so both are positive normal floats for any CPT in [0, 1]. NaN (never
// observed) gives NaN. Bit operations instead of selects keep the loop vectorisable.
FUSION_CORE_HOT float messageFor(float evidence, QuantizedReliability r) {
  std::uint32_t bits;
  std::memcpy(&bits, &evidence, sizeof bits);
  const std::uint32_t never = 0u - static_cast<std::uint32_t>((bits & 0x7fffffffu) > 0x7f800000u);
  const std::uint32_t finite_bits = bits & ~never;  // NaN -> 0
  float l;
  std::memcpy(&l, &finite_bits, sizeof l);
  const float q = fastExp(l);
  const float hit = static_cast<float>(r.hit) * (1.0f / 255.0f);
  const float false_alarm = static_cast<float>(r.false_alarm) * (1.0f / 255.0f);
  const float m = fastLog((hit * q + (1.0f - hit)) / (false_alarm * q + (1.0f - false_alarm)));
  std::uint32_t m_bits;
  std::memcpy(&m_bits, &m, sizeof m_bits);
  m_bits |= never & 0x7fc00000u;  // quiet NaN
  float out;
  std::memcpy(&out, &m_bits, sizeof out);
  return out;
}

// keepsReadingDirection (cell_belief.h) on the stored 2-byte CPTs, without logarithms: with
// q = e^l a message is ln(A/B), A = hit q + 1 - hit, B = fa q + 1 - fa, so the messages compare
// as A_new B_old against A_old B_new. Most cells skip even that: a CPT that is at least as
// discriminating (hit not lower, false alarm not higher) can only move a message whose evidence
// is (>= 0 after a confirming reading) further up, a less discriminating one a negative message
// (<= 0 after a confirming reading) toward 0, i.e. up; mirrored for a disconfirming reading. At
// saturated evidence (the clamp leaves it unchanged) a less discriminating CPT would only move
// the message back toward 0, against the reading: it is not taken.
FUSION_CORE_HOT bool takesNewReliability(float before, float after, float reading_log_ratio,
                                         QuantizedReliability stored,
                                         QuantizedReliability current) {
  if (stored == current) return false;  // nothing to choose
  const bool sharper = current.hit >= stored.hit && current.false_alarm <= stored.false_alarm;
  const bool blunter = current.hit <= stored.hit && current.false_alarm >= stored.false_alarm;
  if (reading_log_ratio > 0.0f) {
    if ((sharper && after >= 0.0f) || (blunter && after <= 0.0f)) return true;
    // Saturated evidence (unchanged by the clamp): only the CPT can move the message.
    if (after == before && after > 0.0f && blunter) return false;
  } else if (reading_log_ratio < 0.0f) {
    if ((sharper && after <= 0.0f) || (blunter && after >= 0.0f)) return true;
    if (after == before && after < 0.0f && blunter) return false;
  }
  const float q_before = fastExp(before), q_after = fastExp(after);
  const auto ratio = [](QuantizedReliability r, float q, float& a, float& b) {
    const float hit = static_cast<float>(r.hit) * (1.0f / 255.0f);
    const float false_alarm = static_cast<float>(r.false_alarm) * (1.0f / 255.0f);
    a = hit * q + (1.0f - hit);
    b = false_alarm * q + (1.0f - false_alarm);
  };
  float a_old, b_old, a_new, b_new;
  ratio(stored, q_before, a_old, b_old);
  ratio(current, q_after, a_new, b_new);
  const float lhs = a_new * b_old, rhs = a_old * b_new;  // message_after vs message_before
  if (reading_log_ratio > 0.0f) return lhs >= rhs;
  if (reading_log_ratio < 0.0f) return lhs <= rhs;
  return lhs == rhs;
}

}  // namespace

FUSION_CORE_HOT void LocalMap::updateReliability(std::size_t i, bool seen, float before,
                                                 float after, float reading_log_ratio,
                                                 QuantizedReliability reliability) {
  QuantizedReliability& stored = reliability_.values()[i];
  if (!seen || takesNewReliability(before, after, reading_log_ratio, stored, reliability)) {
    stored = reliability;
  }
}

FUSION_CORE_HOT void LocalMap::accumulateStored(CellIndex cell, float log_ratio,
                                                QuantizedReliability reliability) {
  const std::size_t i = evidence_.offset(cell);
  float& e = evidence_.values()[i];
  const bool seen = e == e;              // NaN = never observed
  const float before = seen ? e : 0.0f;  // never observed starts at 0
  const float sum = before + log_ratio;
  const float bound = params_.evidence_bound;
  e = sum > bound ? bound : (sum < -bound ? -bound : sum);
  updateReliability(i, seen, before, e, log_ratio, reliability);
  markChanged(cell);
}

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
  if (max_extent_cells <= 0 || max_extent_cells > 1000000000) {
    throw std::invalid_argument(where + "max_extent_cells must be in [1, 1e9]");
  }
}

LocalMap::LocalMap(const GridGeometry& geometry, const LocalMapParams& params)
    : geometry_(geometry),
      params_(params),
      evidence_(params.growth_chunk_cells, kNeverObserved),
      reliability_(params.growth_chunk_cells, QuantizedReliability{}) {
  params_.validate("local map: ");
  // An unbounded (Elfes) store is bounded at a log ratio of 40 (P = 1 - 4e-18): the message
  // arithmetic stays finite in float.
  params_.evidence_bound = std::min(params_.evidence_bound, kMaxEvidence);
  limit_ = extentBox(params_.max_extent_cells);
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
  if (!evidence_.contains(cell)) {
    if (!limit_.contains(cell)) {
      ++rejected_outside_;
      return;
    }
    growFor(CellBox::of(cell, cell));
  }
  accumulateStored(cell, reading_log_ratio, reliability);
}

bool LocalMap::assimilate(CellIndex cell, const Likelihood& reading,
                          const Reliability& reliability) {
  if (!isUsable(reading)) return false;
  if (!evidence_.contains(cell)) {
    if (!limit_.contains(cell)) {
      ++rejected_outside_;
      return false;
    }
    growFor(CellBox::of(cell, cell));
  }
  const std::size_t i = evidence_.offset(cell);
  float& e = evidence_.values()[i];
  const bool seen = !std::isnan(e);
  const float before = seen ? e : 0.0f;
  e = accumulate(before, reading, params_.evidence_bound);
  updateReliability(i, seen, before, e, logRatio(reading), QuantizedReliability::from(reliability));
  markChanged(cell);
  return true;
}

// Storage grows once per reading (footprint), then each cell is a direct accumulation. A
// footprint beyond the map's extent rejects the whole reading.
ReadingStatus LocalMap::assimilate(SonarEvidence& evidence, const RangeReading& reading) {
  bool outside = false;
  const ReadingStatus status = evidence.forEachCell(
      geometry_, reading, [this, &outside](const CellBox& box) { outside = !footprint(box); },
      [this, &outside](const CellEvidence& e) FUSION_CORE_HOT_LAMBDA {
        if (!outside) accumulateStored(e.cell, e.log_ratio, e.reliability);
      });
  return status;
}

ScanOutcome LocalMap::assimilate(VisionScanEvidence& evidence, const RangeScan& scan) {
  bool outside = false;
  return evidence.forEachCell(
      geometry_, scan, [this, &outside](const CellBox& box) { outside = !footprint(box); },
      [this, &outside](const CellEvidence& e) FUSION_CORE_HOT_LAMBDA {
        if (!outside) accumulateStored(e.cell, e.log_ratio, e.reliability);
      });
}

bool LocalMap::footprint(const CellBox& box) {
  if (!limit_.contains(box.min) || !limit_.contains(box.max)) {
    ++rejected_outside_;
    return false;
  }
  growFor(box);
  return true;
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
    for (std::size_t x = 0; x < count; ++x) out[x] = messageFor(e[x], r[x]);
    span = RowSpan{};
  }
  observed_.include(changed_);
  changed_ = CellBox{};
}

}  // namespace fusion_core::environment
