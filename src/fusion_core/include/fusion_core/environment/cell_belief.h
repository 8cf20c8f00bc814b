// The per-cell Bayesian network of thesis chapter 4 (Fig 4-11), in the compact form the maps store:
// one cell-state node (occupied / free) with a prior, and one child node per environment sensor.
// Each sensor child keeps its accumulated evidence (the thesis's accumulated lambda, A.21) as the
// bounded log ratio ln(Lambda(+)/Lambda(-)), and the reliability (CPT, 4.18/4.21) at which that
// cell was last observed by that sensor. The belief is alpha * pi * prod_k lambda_k (4.10, A.20).
// This is the hot path of the maps: header-only, no allocation.
#pragma once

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

// Accumulated evidence += ln(lambda(+)/lambda(-)), clamped to [-bound, bound] (A.21).
// Non-finite or non-positive likelihood components leave the evidence unchanged (caller counts it).
float accumulate(float log_ratio, const Likelihood& reading, float bound = kDefaultEvidenceBound);

CellMessage message(float log_ratio, const Reliability& reliability);

// P(occupied) = alpha * prior(occ) * prod_k lambda_k(occ), over `count` sensor children.
double belief(double prior_occupied, const CellMessage* messages, int count);

}  // namespace fusion_core::environment
