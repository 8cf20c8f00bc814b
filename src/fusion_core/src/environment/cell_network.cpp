#include "fusion_core/environment/cell_network.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fusion_core::environment {
namespace {

bool isProbability(double p) { return p >= 0.0 && p <= 1.0; }

}  // namespace

CellNetwork::CellNetwork(double prior_occupied, double evidence_bound)
    : prior_(prior_occupied), bound_(evidence_bound) {
  if (!isProbability(prior_occupied))
    throw std::invalid_argument("cell network: prior must be in [0, 1], got " +
                                std::to_string(prior_occupied));
  if (!(evidence_bound > 0.0))
    throw std::invalid_argument("cell network: evidence bound must be > 0 (inf = none), got " +
                                std::to_string(evidence_bound));
  cell_ = net_.addVariable("cell", 2);  // state 0 = occupied, 1 = free
}

int CellNetwork::addSensor(std::string name) {
  Sensor s;
  s.name = std::move(name);
  s.node = net_.addVariable(s.name, 2);  // state 0 = "+" (object), 1 = "-"
  net_.addEdge(cell_, s.node);
  sensors_.push_back(s);
  alive_.push_back(true);
  dirty_ = true;
  return static_cast<int>(sensors_.size()) - 1;
}

bool CellNetwork::hasSensor(int id) const {
  return id >= 0 && id < static_cast<int>(sensors_.size()) && alive_[id];
}

CellNetwork::Sensor& CellNetwork::sensor(int id) {
  if (!hasSensor(id)) throw std::invalid_argument("cell network: no sensor " + std::to_string(id));
  return sensors_[id];
}

const CellNetwork::Sensor& CellNetwork::sensor(int id) const {
  if (!hasSensor(id)) throw std::invalid_argument("cell network: no sensor " + std::to_string(id));
  return sensors_[id];
}

void CellNetwork::removeSensor(int id) {
  net_.removeLeaf(sensor(id).node);
  alive_[id] = false;
  dirty_ = true;
}

bool CellNetwork::observe(int id, const Likelihood& reading, const Reliability& reliability) {
  Sensor& s = sensor(id);
  if (!isUsable(reading)) return false;
  const double log_ratio_before = std::log(s.occupied) - std::log(s.free);
  // A.21 on the normalised vector: Lambda <- Lambda * lambda_ext, renormalised.
  const double occupied = s.occupied * reading.occupied;
  const double free = s.free * reading.free;
  const double total = occupied + free;
  if (!(total > 0.0) || !std::isfinite(total)) return false;
  s.occupied = occupied / total;
  s.free = free / total;
  // Bound: |ln Lambda(+)/Lambda(-)| <= bound  <=>  Lambda(+) in [1/(1+e^b), 1/(1+e^-b)].
  if (std::isfinite(bound_) && std::abs(std::log(s.occupied) - std::log(s.free)) > bound_) {
    const double sign = s.occupied > s.free ? 1.0 : -1.0;
    s.occupied = 1.0 / (1.0 + std::exp(-sign * bound_));
    s.free = 1.0 / (1.0 + std::exp(sign * bound_));
  }
  // The stored CPT follows keepsReadingDirection (cell_belief.h): a confirming reading never
  // lowers the belief.
  s.reliability = reliabilityAfterReading(log_ratio_before, std::log(s.occupied) - std::log(s.free),
                                          reading, s.reliability, reliability);
  dirty_ = true;
  return true;
}

void CellNetwork::setReliability(int id, const Reliability& reliability) {
  sensor(id).reliability = reliability;
  dirty_ = true;
}

void CellNetwork::forgetPrior(const ForgettingMatrix& m) {
  prior_ = m.stay * prior_ + (1.0 - m.stay) * (1.0 - prior_);
  dirty_ = true;
}

void CellNetwork::forgetSensor(int id, const ForgettingMatrix& m) {
  Sensor& s = sensor(id);
  const double occupied = m.stay * s.occupied + (1.0 - m.stay) * s.free;
  s.free = (1.0 - m.stay) * s.occupied + m.stay * s.free;
  s.occupied = occupied;
  dirty_ = true;
}

void CellNetwork::setPrior(double prior_occupied) {
  if (!isProbability(prior_occupied))
    throw std::invalid_argument("cell network: prior must be in [0, 1], got " +
                                std::to_string(prior_occupied));
  prior_ = prior_occupied;
  dirty_ = true;
}

void CellNetwork::sync() const {
  if (!dirty_) return;
  net_.setCpt(cell_, {prior_, 1.0 - prior_});
  for (std::size_t k = 0; k < sensors_.size(); ++k) {
    if (!alive_[k]) continue;
    const Sensor& s = sensors_[k];
    const double hit = s.reliability.hit;
    const double false_alarm = s.reliability.false_alarm;
    // Rows = cell state (occupied, free), columns = reading (+, -) (4.18 as corrected).
    net_.setCpt(s.node, {hit, 1.0 - hit, false_alarm, 1.0 - false_alarm});
    net_.setEvidence(s.node, {s.occupied, s.free});
  }
  net_.propagate();
  dirty_ = false;
}

double CellNetwork::belief() const {
  sync();
  return net_.belief(cell_)[0];
}

double CellNetwork::accumulated(int id) const { return sensor(id).occupied; }

double CellNetwork::logRatio(int id) const {
  const Sensor& s = sensor(id);
  return std::log(s.occupied) - std::log(s.free);
}

std::array<double, 2> CellNetwork::piMessage(int id) const {
  const int node = sensor(id).node;
  sync();
  const Distribution& m = net_.message(cell_, node);
  return {m[0], m[1]};
}

std::array<double, 2> CellNetwork::lambdaMessage(int id) const {
  const int node = sensor(id).node;
  sync();
  const Distribution& m = net_.message(node, cell_);
  return {m[0], m[1]};
}

double CellNetwork::sensorBelief(int id) const {
  const int node = sensor(id).node;
  sync();
  return net_.belief(node)[0];
}

const Polytree& CellNetwork::polytree() const {
  sync();
  return net_;
}

}  // namespace fusion_core::environment
