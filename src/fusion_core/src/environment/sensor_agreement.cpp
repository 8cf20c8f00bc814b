#include "fusion_core/environment/sensor_agreement.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fusion_core::environment {

void SensorAgreementParams::validate(const std::string& where) const {
  if (!(confident_log_ratio >= 0.0) || !std::isfinite(confident_log_ratio)) {
    throw std::invalid_argument(where + "confident_log_ratio must be finite and >= 0");
  }
  if (!(min_message_change >= 0.0) || !std::isfinite(min_message_change)) {
    throw std::invalid_argument(where + "min_message_change must be finite and >= 0");
  }
  if (!(time_constant_s > 0.0)) {
    throw std::invalid_argument(where + "time_constant_s must be > 0 (inf: no decay)");
  }
  if (!(min_cells >= 0.0) || !std::isfinite(min_cells)) {
    throw std::invalid_argument(where + "min_cells must be finite and >= 0");
  }
  if (!(contradiction_threshold >= 0.0 && contradiction_threshold < 1.0)) {
    throw std::invalid_argument(where + "contradiction_threshold must be in [0, 1)");
  }
}

const char* toString(SensorVerdict verdict) {
  switch (verdict) {
    case SensorVerdict::kUnjudged:
      return "unjudged";
    case SensorVerdict::kAgrees:
      return "agrees";
    case SensorVerdict::kContradicts:
      return "contradicts";
  }
  return "?";
}

SensorAgreement::SensorAgreement(const SensorAgreementParams& params) : params_(params) {
  params_.validate("sensor agreement: ");
}

SensorJudgement& SensorAgreement::judgement(const std::string& sensor) {
  for (SensorJudgement& j : judgements_) {
    if (j.sensor == sensor) return j;
  }
  judgements_.push_back(SensorJudgement{});
  judgements_.back().sensor = sensor;
  return judgements_.back();
}

SensorJudgement SensorAgreement::decayed(const SensorJudgement& j, double now_s) const {
  SensorJudgement out = j;
  const double dt = now_s - j.last_time_s;
  if (dt > 0.0 && std::isfinite(params_.time_constant_s)) {
    const double keep = std::exp(-dt / params_.time_constant_s);
    for (double* count : {&out.hits, &out.misses, &out.rejections, &out.false_alarms}) {
      *count *= keep;
    }
  }
  if (dt > 0.0) out.last_time_s = now_s;
  out.verdict = verdictOf(out);
  return out;
}

SensorVerdict SensorAgreement::verdictOf(const SensorJudgement& j) const {
  const bool occupied_judged =
      j.occupiedCompared() >= params_.min_cells && j.occupiedCompared() > 0;
  const bool free_judged = j.freeCompared() >= params_.min_cells && j.freeCompared() > 0;
  if (!occupied_judged && !free_judged) return SensorVerdict::kUnjudged;
  const bool contradicts = (occupied_judged && j.missShare() > params_.contradiction_threshold) ||
                           (free_judged && j.falseAlarmShare() > params_.contradiction_threshold);
  return contradicts ? SensorVerdict::kContradicts : SensorVerdict::kAgrees;
}

const SensorJudgement& SensorAgreement::assess(const std::string& sensor, const MapPatch& patch,
                                               const GlobalMap& map, double now_s) {
  SensorJudgement& j = judgement(sensor);
  j = decayed(j, now_s);
  if (!patch.consistent()) return j;
  const float confident = static_cast<float>(params_.confident_log_ratio);
  const float min_change = static_cast<float>(params_.min_message_change);
  std::size_t i = 0;
  std::uint64_t counts[2][2] = {{0, 0}, {0, 0}};  // [rest occupied][sensor occupied]
  for (std::int32_t y = patch.box.min.y; y <= patch.box.max.y; ++y) {
    for (std::int32_t x = patch.box.min.x; x <= patch.box.max.x; ++x, ++i) {
      const float mine = patch.message_log_ratio[i];
      if (!(std::fabs(mine) >= confident)) continue;  // NaN (no message) or not confident
      const float previous = map.message(sensor, {x, y});
      if (std::fabs(mine - previous) < min_change) continue;  // re-sent, not re-observed
      const float others = map.othersLogit(sensor, {x, y});
      if (!(std::fabs(others) >= confident)) continue;  // NaN: nobody else knows the cell
      ++counts[others > 0.0f][mine > 0.0f];
    }
  }
  j.hits += static_cast<double>(counts[1][1]);
  j.misses += static_cast<double>(counts[1][0]);
  j.rejections += static_cast<double>(counts[0][0]);
  j.false_alarms += static_cast<double>(counts[0][1]);
  j.compared_total += counts[0][0] + counts[0][1] + counts[1][0] + counts[1][1];
  j.verdict = verdictOf(j);
  return j;
}

std::vector<SensorJudgement> SensorAgreement::judgements(double now_s) const {
  std::vector<SensorJudgement> out;
  out.reserve(judgements_.size());
  for (const SensorJudgement& j : judgements_) out.push_back(decayed(j, now_s));
  return out;
}

void SensorAgreement::forget(const std::string& sensor) {
  judgements_.erase(std::remove_if(judgements_.begin(), judgements_.end(),
                                   [&](const SensorJudgement& j) { return j.sensor == sensor; }),
                    judgements_.end());
}

}  // namespace fusion_core::environment
