// The per-cell Bayesian network of thesis chapter 4 (Fig 4-11), in the compact form the maps store:
// one cell-state node (occupied / free) with a prior, and one child node per environment sensor.
// Each sensor child keeps its accumulated evidence (the thesis's accumulated lambda, A.21) as the
// bounded log ratio ln(Lambda(+)/Lambda(-)), and a reliability (CPT, 4.18/4.21): the one of the
// cell's last observation unless that would move the belief against the reading
// (keepsReadingDirection below). The belief is alpha * pi * prod_k lambda_k (4.10, A.20).
// This is the hot path of the maps: header-only, no allocation.
#pragma once

#include <algorithm>
#include <cmath>

namespace fusion_core::environment {

// A sensor's estimate for one cell: the likelihood vector (lambda(+s), lambda(-s)) of one reading,
// e.g. (0.7, 0.2). It need not sum to one; only its ratio matters.
struct Likelihood {
  double occupied = 1.0;
  double free = 1.0;
};

// The CPT of a sensor child node for one cell, rows = cell state, columns = reading:
//   M = [[P(+|occ), P(-|occ)], [P(+|free), P(-|free)]] = [[hit, 1-hit], [false_alarm,
//   1-false_alarm]].
// Identity (hit 1, false_alarm 0) is Elfes' grid (thesis 4.4.1).
struct Reliability {
  float hit = 0.5f;          // P(+ | occupied), sensitivity
  float false_alarm = 0.5f;  // P(+ | free), 1 - specificity
};

// Reliability that carries no information (both rows equal): the cell keeps its belief.
constexpr Reliability kUninformative{0.5f, 0.5f};

// The lambda message from a sensor child to the cell node (A.14/4.14): lambda(x) = sum_s M(s|x)
// Lambda(s), with Lambda normalised to (p, 1-p), p = 1/(1+exp(-log_ratio)).
struct CellMessage {
  double occupied = 1.0;
  double free = 1.0;
};

// Bound of the accumulated evidence |ln Lambda(+)/Lambda(-)|: finite so the map reacts to a change
// after a long constant input (thesis Figs 4-28/4-29: ~15 readings weak, ~2 strong). Default ln 19
// = normalised accumulated lambda clamped to [0.05, 0.95]; infinity disables it (Elfes mode).
constexpr float kDefaultEvidenceBound = 2.944439f;

// True when `reading` can be accumulated: both components finite and positive.
inline bool isUsable(const Likelihood& reading) {
  return std::isfinite(reading.occupied) && std::isfinite(reading.free) && reading.occupied > 0.0 &&
         reading.free > 0.0;
}

// Double-precision form of accumulate() (same rule, no rounding to float): for reference
// computations and tests. A NaN or negative bound is treated as "no bound".
inline double accumulateLogRatio(double log_ratio, const Likelihood& reading, double bound) {
  if (!isUsable(reading)) return log_ratio;
  const double sum = log_ratio + (std::log(reading.occupied) - std::log(reading.free));
  if (!(bound >= 0.0)) return sum;  // NaN or negative bound
  return std::clamp(sum, -bound, bound);
}

// Accumulated evidence += ln(lambda(+)/lambda(-)), clamped to [-bound, bound] (A.21).
// Non-finite or non-positive likelihood components leave the evidence unchanged (caller counts it).
inline float accumulate(float log_ratio, const Likelihood& reading,
                        float bound = kDefaultEvidenceBound) {
  return static_cast<float>(accumulateLogRatio(log_ratio, reading, bound));
}

// Double-precision form of message(). Both components of the normalised Lambda are computed
// directly (p = 1/(1+e^-l), 1-p = 1/(1+e^l)) so a large |l| keeps its precision; l = +-inf gives
// Lambda = (1, 0) / (0, 1).
inline CellMessage messageFromLogRatio(double log_ratio, const Reliability& reliability) {
  const double p = 1.0 / (1.0 + std::exp(-log_ratio));
  const double q = 1.0 / (1.0 + std::exp(log_ratio));
  const double hit = reliability.hit;
  const double false_alarm = reliability.false_alarm;
  return {hit * p + (1.0 - hit) * q, false_alarm * p + (1.0 - false_alarm) * q};
}

inline CellMessage message(float log_ratio, const Reliability& reliability) {
  return messageFromLogRatio(log_ratio, reliability);
}

// ln(lambda(occ)/lambda(free)) of messageFromLogRatio().
inline double messageLogRatio(double log_ratio, const Reliability& reliability) {
  const CellMessage m = messageFromLogRatio(log_ratio, reliability);
  return std::log(m.occupied) - std::log(m.free);
}

// Which CPT a sensor child keeps after a reading. Thesis eq. 4.14 weighs the accumulated Lambda
// with the CPT of the current reading (P(s_{t+1}|x)), so a cell saturated from 1 m dropped from
// 0.84 to 0.64 after one *confirming* reading from 4 m; yet chapter 4 says repeated readings
// reinforce the belief (Fig 4-19a) and the limit is that of the closest range (Fig 4-20). Rule
// kept here: the reading's CPT replaces the stored one only if, through it, the lambda message
// moves in the reading's direction (up for lambda(+) > lambda(-), down for <, unchanged for a
// neutral reading); otherwise the stored CPT stays. As lambda messages are monotone in Lambda for
// any CPT with hit >= false_alarm (thesis claim 26), confirming evidence then never lowers the
// belief and disconfirming evidence never raises it. At a constant range it is eq. 4.14 exactly.
// message_* are the message log ratios before the reading (stored CPT) and after it (new CPT).
inline bool keepsReadingDirection(double message_before, double message_after,
                                  double reading_log_ratio) {
  if (reading_log_ratio > 0.0) return message_after >= message_before;
  if (reading_log_ratio < 0.0) return message_after <= message_before;
  return message_after == message_before;
}

// The CPT after a reading, by keepsReadingDirection, for the double-precision reference forms:
// log_ratio_before / after = accumulated evidence before and after the reading.
inline Reliability reliabilityAfterReading(double log_ratio_before, double log_ratio_after,
                                           const Likelihood& reading, const Reliability& stored,
                                           const Reliability& current) {
  const double before = messageLogRatio(log_ratio_before, stored);
  const double after = messageLogRatio(log_ratio_after, current);
  const double reading_log_ratio = std::log(reading.occupied) - std::log(reading.free);
  return keepsReadingDirection(before, after, reading_log_ratio) ? current : stored;
}

// P(occupied) = alpha * prior(occ) * prod_k lambda_k(occ), over `count` sensor children.
// Each message is normalised before it is multiplied in, so many sensors cannot underflow. If the
// product vanishes for both states (certain, contradictory messages through identity CPTs) or the
// prior is not a probability, the prior is returned unchanged (documented no-op).
inline double belief(double prior_occupied, const CellMessage* messages, int count) {
  double occupied = prior_occupied;
  double free = 1.0 - prior_occupied;
  for (int k = 0; k < count; ++k) {
    const double sum = messages[k].occupied + messages[k].free;
    if (!(sum > 0.0) || !std::isfinite(sum)) continue;  // a malformed message carries nothing
    occupied *= messages[k].occupied / sum;
    free *= messages[k].free / sum;
  }
  const double total = occupied + free;
  if (!(total > 0.0) || !std::isfinite(total)) return prior_occupied;
  return occupied / total;
}

}  // namespace fusion_core::environment
