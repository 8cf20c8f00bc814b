#include "fusion_core/environment/polytree.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>
#include <random>

namespace fusion_core::environment {
namespace {

// Messages are scale-free (alpha renormalises): normalise them so long products cannot underflow.
void normalise(Distribution& v) {
  const double sum = std::accumulate(v.begin(), v.end(), 0.0);
  if (sum > 0.0 && std::isfinite(sum))
    for (double& x : v) x /= sum;
}

void validateLambda(const Distribution& lambda, int states, const std::string& node) {
  if (static_cast<int>(lambda.size()) != states)
    throw PolytreeError("polytree: evidence for '" + node + "' has " +
                        std::to_string(lambda.size()) + " entries, expected " +
                        std::to_string(states));
  double sum = 0.0;
  for (double x : lambda) {
    if (!(x >= 0.0) || !std::isfinite(x))
      throw PolytreeError("polytree: evidence for '" + node + "' must be finite and >= 0, got " +
                          std::to_string(x));
    sum += x;
  }
  if (!(sum > 0.0)) throw PolytreeError("polytree: evidence for '" + node + "' is all zero");
}

}  // namespace

PolytreeNode::PolytreeNode(std::string name, int states)
    : name_(std::move(name)), states_(states), evidence_(states, 1.0) {
  if (states < 1) throw PolytreeError("polytree: variable '" + name_ + "' needs >= 1 state");
  connect({});
}

void PolytreeNode::connect(const std::vector<int>& parent_states) {
  parent_states_ = parent_states;
  const int rows =
      std::accumulate(parent_states_.begin(), parent_states_.end(), 1, std::multiplies<int>());
  cpt_.assign(static_cast<std::size_t>(rows) * states_, 1.0 / states_);
  reset();
}

void PolytreeNode::setCpt(std::vector<double> table) {
  if (table.size() != cpt_.size())
    throw PolytreeError("polytree: CPT of '" + name_ + "' has " + std::to_string(table.size()) +
                        " entries, expected " + std::to_string(cpt_.size()) +
                        " (parent configurations x states)");
  for (std::size_t row = 0; row * states_ < table.size(); ++row) {
    double sum = 0.0;
    for (int x = 0; x < states_; ++x) {
      const double p = table[row * states_ + x];
      if (!(p >= 0.0 && p <= 1.0))
        throw PolytreeError("polytree: CPT of '" + name_ + "' row " + std::to_string(row) +
                            " has an entry outside [0, 1]: " + std::to_string(p));
      sum += p;
    }
    if (std::abs(sum - 1.0) > 1e-9)
      throw PolytreeError("polytree: CPT of '" + name_ + "' row " + std::to_string(row) +
                          " sums to " + std::to_string(sum) + ", not 1");
  }
  cpt_ = std::move(table);
}

void PolytreeNode::setEvidence(Distribution lambda) {
  validateLambda(lambda, states_, name_);
  evidence_ = std::move(lambda);
}

void PolytreeNode::multiplyEvidence(const Distribution& lambda) {
  validateLambda(lambda, states_, name_);
  Distribution product(states_);
  for (int x = 0; x < states_; ++x) product[x] = evidence_[x] * lambda[x];
  normalise(product);
  validateLambda(product, states_, name_);  // a zero product would make the node impossible
  evidence_ = std::move(product);
}

void PolytreeNode::reset() {
  pi_in_.assign(parents_.size(), Distribution());
  lambda_in_.assign(children_.size(), Distribution());
  sent_to_parent_.assign(parents_.size(), false);
  sent_to_child_.assign(children_.size(), false);
}

int PolytreeNode::parentIndex(int id) const {
  const auto it = std::find(parents_.begin(), parents_.end(), id);
  return it == parents_.end() ? -1 : static_cast<int>(it - parents_.begin());
}

int PolytreeNode::childIndex(int id) const {
  const auto it = std::find(children_.begin(), children_.end(), id);
  return it == children_.end() ? -1 : static_cast<int>(it - children_.begin());
}

void PolytreeNode::receive(int from, const Distribution& values) {
  if (const int i = parentIndex(from); i >= 0) {
    pi_in_[i] = values;
  } else if (const int j = childIndex(from); j >= 0) {
    lambda_in_[j] = values;
  } else {
    throw PolytreeError("polytree: '" + name_ + "' got a message from a non-neighbour");
  }
}

int PolytreeNode::received() const {
  int q = 0;
  for (const Distribution& m : pi_in_) q += !m.empty();
  for (const Distribution& m : lambda_in_) q += !m.empty();
  return q;
}

const Distribution& PolytreeNode::messageFrom(int neighbour) const {
  static const Distribution kNone;
  if (const int i = parentIndex(neighbour); i >= 0) return pi_in_[i];
  if (const int j = childIndex(neighbour); j >= 0) return lambda_in_[j];
  return kNone;
}

// Sending rule (A.4): with q messages of n + m, a node may send to Z once it has heard from every
// neighbour except (possibly) Z. So: q <= n+m-2 nothing; q = n+m-1 only to the missing one;
// q = n+m everything still pending.
std::vector<PolytreeNode::Outgoing> PolytreeNode::sendable() {
  std::vector<Outgoing> out;
  const int missing = neighbours() - received();
  if (missing > 1) return out;
  for (std::size_t i = 0; i < parents_.size(); ++i) {
    if (sent_to_parent_[i]) continue;
    if (missing == 1 && !pi_in_[i].empty()) continue;  // the missing one is someone else
    out.push_back({parents_[i], false, lambdaToParent(static_cast<int>(i))});
    sent_to_parent_[i] = true;
  }
  for (std::size_t j = 0; j < children_.size(); ++j) {
    if (sent_to_child_[j]) continue;
    if (missing == 1 && !lambda_in_[j].empty()) continue;
    out.push_back({children_[j], true, piToChild(static_cast<int>(j))});
    sent_to_child_[j] = true;
  }
  return out;
}

Distribution PolytreeNode::pi() const {
  // A.15: pi(x) = sum over joint parent configurations of P(x|u) prod_i pi_X(u_i).
  Distribution result(states_, 0.0);
  const std::size_t rows = cpt_.size() / states_;
  std::vector<int> u(parents_.size(), 0);
  for (std::size_t row = 0; row < rows; ++row) {
    double weight = 1.0;
    for (std::size_t i = 0; i < u.size(); ++i) weight *= pi_in_[i][u[i]];
    if (weight != 0.0)
      for (int x = 0; x < states_; ++x) result[x] += cpt_[row * states_ + x] * weight;
    for (int i = static_cast<int>(u.size()) - 1; i >= 0; --i) {  // next configuration
      if (++u[i] < parent_states_[i]) break;
      u[i] = 0;
    }
  }
  normalise(result);
  return result;
}

Distribution PolytreeNode::lambdaExcept(int child_index) const {
  Distribution result = evidence_;
  for (std::size_t j = 0; j < lambda_in_.size(); ++j) {
    if (static_cast<int>(j) == child_index) continue;
    for (int x = 0; x < states_; ++x) result[x] *= lambda_in_[j][x];
  }
  return result;
}

Distribution PolytreeNode::lambda() const {
  Distribution result = lambdaExcept(-1);
  normalise(result);
  return result;
}

Distribution PolytreeNode::piToChild(int child_index) const {
  // A.17, with the node's own evidence as one more child: pi(x) lambda_ext(x) prod_{k!=j} lambda_k.
  Distribution result = pi();
  const Distribution rest = lambdaExcept(child_index);
  for (int x = 0; x < states_; ++x) result[x] *= rest[x];
  normalise(result);
  return result;
}

Distribution PolytreeNode::lambdaToParent(int parent_index) const {
  // A.19: lambda_X(u_i) = sum_x lambda(x) sum_{u_l, l != i} P(x|u) prod_{l != i} pi_X(u_l).
  const Distribution own = lambda();
  Distribution result(parent_states_[parent_index], 0.0);
  const std::size_t rows = cpt_.size() / states_;
  std::vector<int> u(parents_.size(), 0);
  for (std::size_t row = 0; row < rows; ++row) {
    double weight = 1.0;
    for (std::size_t l = 0; l < u.size(); ++l)
      if (static_cast<int>(l) != parent_index) weight *= pi_in_[l][u[l]];
    if (weight != 0.0) {
      double expected = 0.0;
      for (int x = 0; x < states_; ++x) expected += cpt_[row * states_ + x] * own[x];
      result[u[parent_index]] += weight * expected;
    }
    for (int i = static_cast<int>(u.size()) - 1; i >= 0; --i) {
      if (++u[i] < parent_states_[i]) break;
      u[i] = 0;
    }
  }
  normalise(result);
  return result;
}

Distribution PolytreeNode::belief() const {
  Distribution result = pi();
  const Distribution l = lambda();
  for (int x = 0; x < states_; ++x) result[x] *= l[x];
  const double sum = std::accumulate(result.begin(), result.end(), 0.0);
  if (!(sum > 0.0))
    throw PolytreeError("polytree: the evidence on '" + name_ + "' is impossible (belief 0)");
  for (double& x : result) x /= sum;
  return result;
}

bool Polytree::contains(int id) const {
  return id >= 0 && id < static_cast<int>(nodes_.size()) && alive_[id];
}

const PolytreeNode& Polytree::node(int id) const {
  if (!contains(id)) throw PolytreeError("polytree: no node " + std::to_string(id));
  return nodes_[id];
}

PolytreeNode& Polytree::mutableNode(int id) {
  if (!contains(id)) throw PolytreeError("polytree: no node " + std::to_string(id));
  propagated_ = false;
  return nodes_[id];
}

int Polytree::addVariable(std::string name, int states) {
  nodes_.emplace_back(std::move(name), states);
  alive_.push_back(true);
  propagated_ = false;
  return static_cast<int>(nodes_.size()) - 1;
}

bool Polytree::connected(int a, int b) const {
  std::vector<bool> seen(nodes_.size(), false);
  std::deque<int> open{a};
  seen[a] = true;
  while (!open.empty()) {
    const int n = open.front();
    open.pop_front();
    if (n == b) return true;
    for (const auto* list : {&nodes_[n].parents_, &nodes_[n].children_})
      for (int m : *list)
        if (!seen[m]) {
          seen[m] = true;
          open.push_back(m);
        }
  }
  return false;
}

void Polytree::addEdge(int parent, int child) {
  node(parent);
  node(child);
  if (parent == child || connected(parent, child))
    throw PolytreeError("polytree: edge '" + nodes_[parent].name() + "' -> '" +
                        nodes_[child].name() +
                        "' would close a loop; the network must stay singly connected");
  PolytreeNode& c = mutableNode(child);
  PolytreeNode& p = mutableNode(parent);
  p.children_.push_back(child);
  p.reset();
  c.parents_.push_back(parent);
  std::vector<int> parent_states;
  for (int id : c.parents_) parent_states.push_back(nodes_[id].states());
  c.connect(parent_states);
}

void Polytree::removeLeaf(int id) {
  PolytreeNode& leaf = mutableNode(id);
  if (!leaf.children_.empty())
    throw PolytreeError("polytree: '" + leaf.name() + "' has children; only leaves can be removed");
  for (int parent : leaf.parents_) {
    auto& siblings = nodes_[parent].children_;
    siblings.erase(std::find(siblings.begin(), siblings.end(), id));
    nodes_[parent].reset();
  }
  leaf.parents_.clear();
  leaf.connect({});
  alive_[id] = false;
}

void Polytree::setCpt(int id, std::vector<double> table) {
  mutableNode(id).setCpt(std::move(table));
}

void Polytree::setEvidence(int id, Distribution lambda) {
  mutableNode(id).setEvidence(std::move(lambda));
}

void Polytree::multiplyEvidence(int id, const Distribution& lambda) {
  mutableNode(id).multiplyEvidence(lambda);
}

Polytree::Statistics Polytree::propagate(std::uint64_t seed) {
  struct InFlight {
    int from;
    PolytreeNode::Outgoing message;
  };
  std::vector<InFlight> in_flight;
  std::mt19937_64 random(seed);
  const auto collect = [&](int id) {
    for (PolytreeNode::Outgoing& m : nodes_[id].sendable()) in_flight.push_back({id, std::move(m)});
  };
  for (std::size_t id = 0; id < nodes_.size(); ++id)
    if (alive_[id]) nodes_[id].reset();
  // Every node looks at its own state; leaves and single-neighbour roots can start (q = n+m-1 = 0).
  for (std::size_t id = 0; id < nodes_.size(); ++id)
    if (alive_[id]) collect(static_cast<int>(id));
  Statistics stats;
  std::size_t next = 0;  // FIFO cursor
  while (next < in_flight.size()) {
    if (seed != 0) {  // deliver a random message among those in flight
      std::uniform_int_distribution<std::size_t> pick(next, in_flight.size() - 1);
      std::swap(in_flight[next], in_flight[pick(random)]);
    }
    InFlight delivery = std::move(in_flight[next++]);
    nodes_[delivery.message.to].receive(delivery.from, delivery.message.values);
    ++stats.messages;
    collect(delivery.message.to);
  }
  propagated_ = true;
  return stats;
}

Distribution Polytree::belief(int id) const {
  const PolytreeNode& n = node(id);
  if (!propagated_)
    throw PolytreeError("polytree: belief of '" + n.name() +
                        "' requested before propagate() (the network changed)");
  return n.belief();
}

const Distribution& Polytree::message(int from, int to) const {
  node(from);
  return node(to).messageFrom(from);
}

}  // namespace fusion_core::environment
