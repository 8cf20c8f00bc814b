#include "fusion_core/environment/polytree.h"

#include <gtest/gtest.h>

#include <functional>
#include <random>

namespace fusion_core::environment {
namespace {

// An independent reference: the joint P(x_1..x_n) = prod_i P(x_i | pa(x_i)) prod_i lambda_i(x_i)
// (A.7 with the evidence as likelihood factors), summed over every configuration.
std::vector<Distribution> bruteForceBeliefs(const Polytree& net) {
  const int n = net.size();
  std::vector<Distribution> marginal(n);
  for (int i = 0; i < n; ++i) marginal[i].assign(net.node(i).states(), 0.0);
  std::vector<int> x(n, 0);
  double total = 0.0;
  while (true) {
    double p = 1.0;
    for (int i = 0; i < n; ++i) {
      const PolytreeNode& v = net.node(i);
      std::size_t row = 0;
      for (int parent : v.parents()) row = row * net.node(parent).states() + x[parent];
      p *= v.cpt()[row * v.states() + x[i]] * v.evidence()[x[i]];
    }
    total += p;
    for (int i = 0; i < n; ++i) marginal[i][x[i]] += p;
    int i = n - 1;
    for (; i >= 0; --i) {
      if (++x[i] < net.node(i).states()) break;
      x[i] = 0;
    }
    if (i < 0) break;
  }
  for (Distribution& m : marginal)
    for (double& v : m) v /= total;
  return marginal;
}

std::vector<double> randomCpt(std::mt19937_64& rng, std::size_t rows, int states) {
  std::uniform_real_distribution<double> u(0.05, 1.0);
  std::vector<double> t;
  for (std::size_t r = 0; r < rows; ++r) {
    std::vector<double> row(states);
    double sum = 0.0;
    for (double& v : row) sum += (v = u(rng));
    for (double& v : row) t.push_back(v / sum);
  }
  return t;
}

// edges[k] = {parent, child} over nodes 0..n-1 forming a polytree.
Polytree build(std::mt19937_64& rng, int n, const std::vector<std::pair<int, int>>& edges,
               int max_states, double evidence_fraction) {
  Polytree net;
  std::uniform_int_distribution<int> states(2, max_states);
  for (int i = 0; i < n; ++i) net.addVariable("x" + std::to_string(i), states(rng));
  for (const auto& [p, c] : edges) net.addEdge(p, c);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    const PolytreeNode& v = net.node(i);
    net.setCpt(i, randomCpt(rng, v.cpt().size() / v.states(), v.states()));
    if (u(rng) < evidence_fraction) {
      Distribution lambda(v.states());
      for (double& l : lambda) l = 0.05 + 2.0 * u(rng);
      net.setEvidence(i, lambda);
    }
  }
  return net;
}

// A random tree skeleton with random edge orientations: always a polytree, with multi-parent nodes.
std::vector<std::pair<int, int>> randomPolytree(std::mt19937_64& rng, int n) {
  std::vector<std::pair<int, int>> edges;
  for (int i = 1; i < n; ++i) {
    const int other = std::uniform_int_distribution<int>(0, i - 1)(rng);
    if (rng() % 2)
      edges.emplace_back(other, i);
    else
      edges.emplace_back(i, other);
  }
  return edges;
}

void expectMatchesBruteForce(Polytree& net, std::uint64_t seed, const std::string& what) {
  const Polytree::Statistics stats = net.propagate(seed);
  int edges = 0;
  for (int i = 0; i < net.size(); ++i) edges += static_cast<int>(net.node(i).parents().size());
  EXPECT_EQ(stats.messages, 2 * edges) << what;  // every node sent to every neighbour once
  const std::vector<Distribution> reference = bruteForceBeliefs(net);
  for (int i = 0; i < net.size(); ++i) {
    EXPECT_TRUE(net.node(i).complete()) << what;
    const Distribution b = net.belief(i);
    for (std::size_t x = 0; x < b.size(); ++x)
      EXPECT_NEAR(b[x], reference[i][x], 1e-12) << what << " node " << i << " state " << x;
  }
}

TEST(Polytree, RandomPolytreesMatchEnumerationInAnyArrivalOrder) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + trial % 7;
    Polytree net = build(rng, n, randomPolytree(rng, n), 3, 0.5);
    for (std::uint64_t seed : {0, 1, 2, 99}) {
      expectMatchesBruteForce(net, seed,
                              "trial " + std::to_string(trial) + " seed " + std::to_string(seed));
    }
  }
}

TEST(Polytree, ChainStarAndMultiParentTopologies) {
  std::mt19937_64 rng(11);
  // Chain U -> X -> Y (Fig A-2).
  Polytree chain = build(rng, 4, {{0, 1}, {1, 2}, {2, 3}}, 4, 1.0);
  expectMatchesBruteForce(chain, 3, "chain");
  // Tree: one cause, several effects (Fig A-3) - the cell network shape.
  Polytree tree = build(rng, 5, {{0, 1}, {0, 2}, {0, 3}, {0, 4}}, 3, 0.8);
  expectMatchesBruteForce(tree, 4, "tree");
  // Polytree X with three parents and two children (Fig A-4).
  Polytree poly = build(rng, 6, {{0, 3}, {1, 3}, {2, 3}, {3, 4}, {3, 5}}, 3, 0.8);
  expectMatchesBruteForce(poly, 5, "three parents");
  // Two multi-parent nodes sharing a parent: v-structures in series.
  Polytree vees = build(rng, 7, {{0, 2}, {1, 2}, {1, 3}, {4, 3}, {3, 5}, {6, 5}}, 3, 0.6);
  expectMatchesBruteForce(vees, 6, "v-structures");
}

// Explaining away through a multi-parent node: with the child unobserved the parents stay
// independent (A.6), observing it couples them (A.3).
TEST(Polytree, ParentsAreIndependentUntilACommonChildIsObserved) {
  Polytree net;
  const int object = net.addVariable("object type", 3);
  const int cell = net.addVariable("cell", 2);
  const int sensor = net.addVariable("sonar", 2);
  const int noise = net.addVariable("noise", 2);
  net.addEdge(object, cell);
  net.addEdge(cell, sensor);
  net.addEdge(noise, sensor);
  net.setCpt(object, {0.5, 0.3, 0.2});
  net.setCpt(noise, {0.9, 0.1});
  net.setCpt(cell, {0.9, 0.1, 0.5, 0.5, 0.05, 0.95});
  // Sensor CPT over (cell, noise): noise makes the reading uninformative.
  net.setCpt(sensor, {0.9, 0.1, 0.5, 0.5, 0.2, 0.8, 0.5, 0.5});
  net.propagate();
  EXPECT_NEAR(net.belief(noise)[1], 0.1, 1e-12);
  EXPECT_NEAR(net.belief(object)[0], 0.5, 1e-12);
  net.setEvidence(sensor, {1.0, 0.0});
  net.propagate(5);
  const std::vector<Distribution> reference = bruteForceBeliefs(net);
  for (int id : {object, cell, sensor, noise})
    for (std::size_t x = 0; x < reference[id].size(); ++x)
      EXPECT_NEAR(net.belief(id)[x], reference[id][x], 1e-12);
  EXPECT_NE(net.belief(noise)[1], 0.1);
}

// Claim 5: a constant lambda vector changes nothing.
TEST(Polytree, NeutralEvidenceChangesNothing) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    const int n = 3 + trial % 5;
    Polytree net = build(rng, n, randomPolytree(rng, n), 3, 0.5);
    net.propagate();
    std::vector<Distribution> before;
    for (int i = 0; i < n; ++i) before.push_back(net.belief(i));
    const int target = trial % n;
    net.multiplyEvidence(target, Distribution(net.node(target).states(), 1.0));
    net.multiplyEvidence((target + 1) % n, Distribution(net.node((target + 1) % n).states(), 0.3));
    net.propagate(trial + 1);
    for (int i = 0; i < n; ++i)
      for (std::size_t x = 0; x < before[i].size(); ++x)
        EXPECT_NEAR(net.belief(i)[x], before[i][x], 1e-13);
  }
}

// Claim 29: sending rule. Record, for every delivered message, how many messages its sender had
// received and from whom: it must have heard from every neighbour except the recipient.
TEST(Polytree, NodesSendOnlyAfterHearingFromAllOtherNeighbours) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 2 + trial % 8;
    Polytree net = build(rng, n, randomPolytree(rng, n), 3, 0.3);
    // Drive copies of the nodes by hand, delivering in a random order.
    std::vector<PolytreeNode> nodes;
    for (int i = 0; i < n; ++i) nodes.push_back(net.node(i));
    for (PolytreeNode& v : nodes) v.reset();
    struct Flight {
      int from;
      PolytreeNode::Outgoing m;
    };
    std::vector<Flight> flights;
    const auto collect = [&](int id) {
      for (auto& m : nodes[id].sendable()) {
        // The sender has heard from every neighbour except (possibly) the recipient.
        const auto& sender = nodes[id];
        for (int p : sender.parents())
          if (p != m.to) {
            EXPECT_FALSE(sender.messageFrom(p).empty());
          }
        for (int c : sender.children())
          if (c != m.to) {
            EXPECT_FALSE(sender.messageFrom(c).empty());
          }
        flights.push_back({id, m});
      }
    };
    for (int i = 0; i < n; ++i) collect(i);
    // Some node can always send: a polytree has leaves, which start (q = n+m-1 = 0).
    if (n > 1) {
      EXPECT_FALSE(flights.empty());
    }
    std::size_t delivered = 0;
    while (!flights.empty()) {
      const std::size_t k = rng() % flights.size();
      Flight f = flights[k];
      flights.erase(flights.begin() + static_cast<long>(k));
      nodes[f.m.to].receive(f.from, f.m.values);
      ++delivered;
      collect(f.m.to);
    }
    // Terminated with every node complete and nothing pending.
    for (auto& v : nodes) {
      EXPECT_TRUE(v.complete());
      EXPECT_TRUE(v.sendable().empty());
    }
    EXPECT_EQ(delivered, 2u * static_cast<std::size_t>(n - 1));
  }
}

TEST(Polytree, RejectsLoopsAndMalformedTables) {
  Polytree net;
  const int a = net.addVariable("a", 2);
  const int b = net.addVariable("b", 2);
  const int c = net.addVariable("c", 2);
  net.addEdge(a, b);
  net.addEdge(a, c);
  EXPECT_THROW(net.addEdge(b, c), PolytreeError);  // a-b-c-a: multiply connected
  EXPECT_THROW(net.addEdge(a, a), PolytreeError);
  EXPECT_THROW(net.addVariable("none", 0), PolytreeError);
  EXPECT_THROW(net.setCpt(b, {0.5, 0.5}), PolytreeError);            // needs 2 rows
  EXPECT_THROW(net.setCpt(b, {0.5, 0.6, 0.5, 0.5}), PolytreeError);  // row sum 1.1
  EXPECT_THROW(net.setCpt(b, {1.5, -0.5, 0.5, 0.5}), PolytreeError);
  EXPECT_THROW(net.setCpt(b, {std::nan(""), 1.0, 0.5, 0.5}), PolytreeError);
  EXPECT_THROW(net.setEvidence(b, {1.0}), PolytreeError);
  EXPECT_THROW(net.setEvidence(b, {std::nan(""), 1.0}), PolytreeError);
  EXPECT_THROW(net.setEvidence(b, {-1.0, 1.0}), PolytreeError);
  EXPECT_THROW(net.setEvidence(b, {0.0, 0.0}), PolytreeError);
  EXPECT_THROW(net.belief(a), PolytreeError);  // not propagated yet
  EXPECT_THROW(net.removeLeaf(a), PolytreeError);
  net.removeLeaf(c);
  net.propagate();
  EXPECT_EQ(net.node(a).children().size(), 1u);
  EXPECT_THROW(net.node(c), PolytreeError);
}

}  // namespace
}  // namespace fusion_core::environment
