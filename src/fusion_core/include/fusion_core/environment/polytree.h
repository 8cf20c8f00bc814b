// Exact belief propagation in a polytree (singly connected Bayesian network) by Pearl's pi/lambda
// message passing, thesis appendix A (A.12-A.21) in the distributed form of [Diez 94] (A.4): every
// variable is an independent node that stores only its own CPT, external evidence and local
// structure (its parents and children), and sends a message to a neighbour Z only once it has
// received the messages of all its other neighbours. There is no global controller: the network
// object only carries messages, in any order (FIFO or shuffled), until no node has anything left to
// send. Discrete variables with any number of states; nodes with any number of parents (the CPT has
// one row per joint parent configuration, Table 4-3), so the cell network can be extended (e.g. an
// object-type node as a parent of a cell, or a cell as a parent of a landmark node).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace fusion_core::environment {

using Distribution = std::vector<double>;

class PolytreeError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// One variable of the network with everything it knows: its local structure, its CPT, its external
// evidence and the messages it has received. It decides by itself which messages it can send.
class PolytreeNode {
 public:
  struct Outgoing {
    int to = -1;
    bool to_child = false;  // pi message (to a child) or lambda message (to a parent)
    Distribution values;
  };

  PolytreeNode(std::string name, int states);

  const std::string& name() const { return name_; }
  int states() const { return states_; }
  const std::vector<int>& parents() const { return parents_; }
  const std::vector<int>& children() const { return children_; }
  const std::vector<double>& cpt() const { return cpt_; }
  const Distribution& evidence() const { return evidence_; }

  // CPT P(x | u_1..u_m): row r = joint parent configuration in mixed radix (first parent most
  // significant), column = own state; for a root it is the prior. Rows must sum to one.
  void setCpt(std::vector<double> table);
  // External evidence lambda_ext(x), replacing the previous one / multiplied into it (A.21).
  void setEvidence(Distribution lambda);
  void multiplyEvidence(const Distribution& lambda);

  // Message passing. reset() forgets every received message (a fresh exchange).
  void reset();
  void receive(int from, const Distribution& values);
  // Messages that the sending rule allows now and that were not sent yet in this exchange.
  std::vector<Outgoing> sendable();
  int received() const;
  bool complete() const { return received() == neighbours(); }
  int neighbours() const { return static_cast<int>(parents_.size() + children_.size()); }

  // pi(x) (A.15), lambda(x) = lambda_ext(x) prod_j lambda_Yj(x) (A.20, A.21), belief alpha pi
  // lambda (A.12). Valid once complete().
  Distribution pi() const;
  Distribution lambda() const;
  Distribution belief() const;
  // The last message received from a neighbour (empty if none).
  const Distribution& messageFrom(int neighbour) const;

 private:
  friend class Polytree;
  void connect(const std::vector<int>& parent_states);  // after the parent list changed
  int parentIndex(int id) const;
  int childIndex(int id) const;
  Distribution lambdaExcept(int child_index) const;     // lambda_ext prod_{k != j} lambda_Yk
  Distribution piToChild(int child_index) const;        // A.17
  Distribution lambdaToParent(int parent_index) const;  // A.19

  std::string name_;
  int states_;
  std::vector<int> parents_, children_;
  std::vector<int> parent_states_;
  std::vector<double> cpt_;
  Distribution evidence_;
  std::vector<Distribution> pi_in_;      // per parent
  std::vector<Distribution> lambda_in_;  // per child
  std::vector<bool> sent_to_parent_, sent_to_child_;
};

class Polytree {
 public:
  struct Statistics {
    int messages = 0;  // delivered in the last propagate(): 2 per edge
  };

  // Returns the node id. Throws PolytreeError for states < 1.
  int addVariable(std::string name, int states);
  // Adds parent -> child. Throws PolytreeError if it would close a loop (not singly connected) or
  // the ids are invalid. The child's CPT is reset to uniform rows.
  void addEdge(int parent, int child);
  // Removes a node without children (e.g. a sensor leaf) and its edges; ids of other nodes stay
  // valid (the slot is left empty). Throws PolytreeError otherwise.
  void removeLeaf(int node);

  void setCpt(int node, std::vector<double> table);
  void setEvidence(int node, Distribution lambda);
  void multiplyEvidence(int node, const Distribution& lambda);

  // One full distributed exchange. Messages in flight are delivered FIFO (seed 0) or in an order
  // shuffled by `seed`; each node sends as soon as its sending rule allows. Returns the count.
  Statistics propagate(std::uint64_t seed = 0);

  // Belief of a node after propagate(); throws PolytreeError if the network changed since.
  Distribution belief(int node) const;
  // The message `from` sent to its neighbour `to` in the last exchange.
  const Distribution& message(int from, int to) const;
  const PolytreeNode& node(int id) const;
  int size() const { return static_cast<int>(nodes_.size()); }
  bool contains(int id) const;

 private:
  PolytreeNode& mutableNode(int id);
  bool connected(int a, int b) const;  // over the undirected skeleton

  std::vector<PolytreeNode> nodes_;
  std::vector<bool> alive_;
  bool propagated_ = false;
};

}  // namespace fusion_core::environment
