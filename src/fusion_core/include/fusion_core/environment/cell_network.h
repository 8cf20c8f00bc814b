// The Bayesian network of one map cell (thesis Fig 4-11 / 4-24, consolidated algorithm of the
// digest's section 9), built on the general polytree engine: a cell-state node (occupied, free)
// whose prior is the a-priori information, and one child node per environment sensor, added or
// removed at run time. Each sensor node keeps its accumulated evidence Lambda (A.21: each reading's
// lambda_ext multiplies it), normalised and bounded; its CPT is the sensor's reliability at the
// range/angle of the last reading, unless that would move the belief against the reading
// (keepsReadingDirection, cell_belief.h). Both forgetting factors (4.6) act on separate stores: the
// prior (pi <- M_x pi) and each sensor's Lambda (Lambda <- M_x Lambda).
//
// This is the reference form. The maps store the same network compactly (cell_belief.h: one float
// log ratio per sensor); both give the same belief.
#pragma once

#include "fusion_core/environment/cell_belief.h"
#include "fusion_core/environment/forgetting.h"
#include "fusion_core/environment/polytree.h"

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace fusion_core::environment {

class CellNetwork {
 public:
  // Throws std::invalid_argument for a prior outside [0, 1] or a bound <= 0 / NaN (infinity = no
  // bound, Elfes mode).
  explicit CellNetwork(double prior_occupied = 0.5, double evidence_bound = kDefaultEvidenceBound);

  // A new sensor child with no evidence (Lambda = (1, 1)) and an uninformative CPT. Returns its id.
  int addSensor(std::string name);
  // The sensor's node leaves the network; its evidence is lost. Throws for an unknown id.
  void removeSensor(int sensor);
  bool hasSensor(int sensor) const;

  // Observation (Fig 4-23 phase 2-3): Lambda <- Lambda * lambda_ext, normalised, clamped so that
  // |ln Lambda(+)/Lambda(-)| <= bound; the sensor's CPT becomes `reliability` (current range)
  // unless through it the message would move against the reading (then the CPT stays).
  // Returns false (and changes nothing) for an unusable reading (NaN, <= 0 components).
  bool observe(int sensor, const Likelihood& reading, const Reliability& reliability);
  // The CPT at the cell's current range without a new reading.
  void setReliability(int sensor, const Reliability& reliability);

  // Prediction (Fig 4-23 phase 1).
  void forgetPrior(const ForgettingMatrix& m);
  void forgetSensor(int sensor, const ForgettingMatrix& m);
  void setPrior(double prior_occupied);

  // P(occupied | all evidence) = alpha pi prod_k lambda_k (A.12, A.20), by message passing.
  double belief() const;
  double prior() const { return prior_; }
  // The normalised accumulated evidence Lambda(+) of a sensor (0.5 = none) and its log ratio.
  double accumulated(int sensor) const;
  double logRatio(int sensor) const;
  // The pi message from the cell to sensor j (A.17): pi(x) prod_{k != j} lambda_k(x), normalised;
  // what the fusion node sends back to each sensor (Ch. 5 step 4).
  std::array<double, 2> piMessage(int sensor) const;
  // The lambda message from sensor j to the cell (A.14), normalised.
  std::array<double, 2> lambdaMessage(int sensor) const;
  // Sensor j's belief that it reads "+": alpha Lambda(s) sum_x M(s|x) pi_j(x).
  double sensorBelief(int sensor) const;
  const Polytree& polytree() const;

 private:
  struct Sensor {
    std::string name;
    int node = -1;
    double occupied = 0.5;  // normalised Lambda(+)
    double free = 0.5;      // normalised Lambda(-), kept apart: 1 - occupied loses precision
    Reliability reliability = {0.5f, 0.5f};
  };
  Sensor& sensor(int id);
  const Sensor& sensor(int id) const;
  void sync() const;  // push prior, CPTs and evidence into the polytree and propagate

  double prior_;
  double bound_;
  std::vector<Sensor> sensors_;
  std::vector<bool> alive_;
  mutable Polytree net_;
  int cell_ = -1;
  mutable bool dirty_ = true;
};

}  // namespace fusion_core::environment
