#pragma once
// The interface of one state-fusion node (thesis 3.3.2, Fig. 3-2), the object a ROS nodelet
// per logical sensor adapts: it takes time-stamped control inputs, its sensor's readings and
// the contributions received from its peers, and returns the contributions to broadcast and
// its estimate. K is the dimension of the exchanged state.

#include "fusion_core/state/chi_square.h"
#include "fusion_core/state/external_validation.h"
#include "fusion_core/state/information_contribution.h"
#include "fusion_core/state/measurement_noise.h"
#include "fusion_core/state/state_types.h"
#include "fusion_core/state/vehicle_model.h"

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace fusion_core {
namespace state {

// How a reading older than its logical sensor's request, but within t_accept, is stamped
// (thesis 3.4.1, Fig. 3-4, case II): with the request time (the thesis) or its own time.
enum class LateReadingStamp { kRequest, kObservation };

struct NodeOptions {
  ChiSquareGate internal_gate{0.99};
  ChiSquareGate external_gate{0.99};
  ExternalValidationMethod external_validation = ExternalValidationMethod::kNew;
  bool accept_untestable = true;  // Rao's S singular: assimilate unvalidated (true) or drop
  double epsilon = 0.01;          // s, assimilation interval (3.61-3.63)
  double accept_delay = 0.02;     // s, t_accept (tacepta) for late physical readings
  LateReadingStamp late_reading_stamp = LateReadingStamp::kRequest;
  bool assimilate_peers = true;  // false: standalone node (own sensor only)
  // s: a contribution stamped later than the node's clock (set by setClock or receive(c, now),
  // the receiver's current time, not its data's stamps) by more than this is rejected and
  // counted (`future`). A node whose clock was never set does not check.
  double future_tolerance = 0.5;
};

// A reading of the node's own sensor. stamp: when the physical sensor observed;
// request_stamp: when the logical sensor asked for it (NaN: no request, e.g. a pushed reading).
struct SensorReading {
  std::uint32_t slot = 0;
  double stamp = 0.0;
  double request_stamp = std::numeric_limits<double>::quiet_NaN();
  MeasurementVector z;
  // The reading's own covariance (m x m, e.g. from the ROS message), used when the node's
  // CovariancePolicy says `reading`; empty: none (the fixed R is used and counted).
  MeasurementMatrix R;
};

enum class ObservationOutcome {
  kValidated,         // updated; a contribution was produced
  kInternalRejected,  // failed the chi-square gate (3.27): prediction kept, nothing sent
  kLate,              // older than its request by more than t_accept
  kObsolete,          // older than the node's last update - epsilon
  kInvalid,           // wrong size, non-finite, bad covariance or failed factorisation
};

// Which factorisation failed (a covariance that is not positive definite): diagnosed and
// counted, the update skipped, never a NaN in the estimate.
enum class NumericalFailure {
  kNone,
  kMeasurementNoise,      // the reading's R (after override and floor)
  kInnovationCovariance,  // S = H P H^T + R of an own reading or of a peer's datum
  kInformationMatrix,     // H Y H^T of a received contribution (3.50)
  kMarginalCovariance,    // the exchanged block of P (variant B marginal contribution)
  kNonFiniteState,        // the update produced a non-finite mean or covariance (undone)
};
const char* numericalFailureName(NumericalFailure failure);

// Per ordered pair (this receiver, a sender): the columns of the thesis's tables 3-2/3-3.
// Every received contribution ends in exactly one of validated / rejected / obsolete /
// overflow, or is still pending; not received = sender's slots - received.
struct PeerCounters {
  std::uint32_t received = 0;
  std::uint32_t validated = 0;
  std::uint32_t rejected = 0;         // failed external validation, or malformed
  std::uint32_t obsolete = 0;         // stamp < last update - epsilon
  std::uint32_t overflow = 0;         // dropped because the queue was full
  std::uint32_t untestable = 0;       // Rao's S singular (also counted in validated or rejected)
  std::uint32_t layout_mismatch = 0;  // another state layout: dropped at receive()
  std::uint32_t future = 0;           // stamped beyond the clock + future_tolerance: dropped
  std::uint32_t malformed = 0;        // H Y H^T not positive definite (also in rejected)
  std::uint32_t slots_seen = 0;       // highest sender slot seen + 1
  std::uint32_t notReceived(std::uint32_t sender_slots) const {
    return sender_slots > received ? sender_slots - received : 0;
  }
};

// The node's own sensor: the thesis's table 3-1 and the late/obsolete readings.
struct NodeStats {
  std::uint32_t readings = 0;
  std::uint32_t validated = 0;
  std::uint32_t internal_rejected = 0;
  std::uint32_t late = 0;
  std::uint32_t obsolete = 0;
  std::uint32_t invalid = 0;
  std::uint32_t missing = 0;  // slots with no reading
  double last_nis = 0.0;      // normalised innovation squared of the last reading
  int last_nis_dof = 0;
  std::uint32_t bad_covariance = 0;      // readings whose R was not a covariance (in invalid)
  std::uint32_t noise_fallback = 0;      // source `reading` without one: the fixed R was used
  std::uint32_t numerical_failures = 0;  // failed factorisations (own readings and peers')
  NumericalFailure last_failure = NumericalFailure::kNone;
  double last_failure_stamp = 0.0;
  std::uint32_t layout_mismatch = 0;  // contributions of another layout, all senders
  std::uint32_t future = 0;           // contributions from the future, all senders
  std::uint32_t unknown_sender = 0;   // contributions naming no sender (or a too long name)
};

// Common-state (x, y, theta) estimate, what a node sends to the best-estimate selector.
struct CommonEstimate {
  double stamp = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
};

template <int K>
class FusionNode {
 public:
  static_assert(K >= 3, "the exchanged state contains (x, y, theta)");
  using ContributionType = Contribution<K>;

  FusionNode(int id, std::string name, const NodeOptions& options)
      : id_(id), name_(std::move(name)), options_(options) {}
  virtual ~FusionNode() = default;

  int id() const { return id_; }
  const std::string& name() const { return name_; }
  const NodeOptions& options() const { return options_; }
  NodeOptions& options() { return options_; }

  // Sets the estimate at `stamp` to the configured initial state (appendix D: x = 0,
  // P = 1000 I) and clears the queue; counters are kept.
  virtual void reset(double stamp) = 0;

  // The demanded control from `stamp` on (broadcast by the selector, thesis Ch. 5).
  virtual bool addControl(double stamp, const Control& u) = 0;

  // Own reading: prediction to its stamp, internal validation (3.27), local update
  // (3.30-3.32). If validated, writes the contribution to broadcast into *out.
  virtual ObservationOutcome observe(const SensorReading& reading, ContributionType* out) = 0;

  // The logical sensor had no reading for this slot (counted; the node still assimilates
  // its peers' data, Ch. 5). Call advanceTo() to predict as well.
  virtual void missedSlot(std::uint32_t slot) = 0;

  // Queues a peer's contribution for the next assimilate(). False if dropped (own id or
  // name, no sender, another layout, from the future, full queue).
  virtual bool receive(const ContributionType& c) = 0;
  // The same with the receiver's clock (e.g. ros::Time::now()) for the future-stamp check.
  bool receive(const ContributionType& c, double now) {
    setClock(now);
    return receive(c);
  }

  // Advances the node's clock (never backwards); contributions later than it by more than
  // options().future_tolerance are rejected.
  void setClock(double now) {
    if (now > now_) now_ = now;
  }
  double clock() const { return now_; }

  // End of the listen window: sorts the queue by stamp, discards obsolete data, predicts to
  // each later group of stamps, validates every contribution against the prediction at its
  // stamp and assimilates the accepted ones jointly (3.38-3.39, 3.72-3.78).
  virtual void assimilate() = 0;

  // Prediction only, to t (ignored if t is not after the last update).
  virtual void advanceTo(double t) = 0;

  // Last-update time and the common-state estimate at it.
  virtual CommonEstimate estimate() const = 0;
  // The common-state estimate predicted to t (does not change the node).
  virtual CommonEstimate predictedEstimate(double t) const = 0;
  virtual double lastUpdate() const = 0;

  // The full local state (with the augmented states): dimension, mean and covariance.
  virtual int stateDim() const = 0;
  virtual std::vector<std::string> stateNames() const = 0;
  virtual double stateValue(int i) const = 0;
  virtual double stateCovariance(int i, int j) const = 0;

  // Per-pair counters of a sender, by numeric id or by name (zeros for an unknown sender).
  const PeerCounters& counters(int sender) const {
    for (const Peer& p : peers_) {
      if (sender >= 0 && p.id == sender) return p.counters;
    }
    return kNoCounters;
  }
  const PeerCounters& counters(std::string_view sender) const {
    for (const Peer& p : peers_) {
      if (p.name.view() == sender) return p.counters;
    }
    return kNoCounters;
  }
  // Every sender heard from, in order of first contact (any number of peers).
  std::size_t peerCount() const { return peers_.size(); }
  std::string peerName(std::size_t i) const { return peers_[i].name.str(); }
  const PeerCounters& peerCounters(std::size_t i) const { return peers_[i].counters; }

  const NodeStats& stats() const { return stats_; }
  std::uint32_t slots() const { return slots_; }

 protected:
  struct Peer {
    PeerName name;
    int id = -1;
    PeerCounters counters;
  };

  void noteSlot(std::uint32_t slot) {
    if (slot + 1 > slots_) slots_ = slot + 1;
  }

  // True if c was sent by this node.
  bool isOwn(const ContributionType& c) const {
    return (c.sender >= 0 && c.sender == id_) ||
           (!c.sender_name.empty() && c.sender_name.view() == name_);
  }

  // Index of c's sender in peers_, added on first contact (the only allocation, once per
  // peer); -1 if c names no sender (no name, negative id) or its name did not fit.
  int peerIndex(const ContributionType& c) {
    if (!c.sender_name.valid() || (c.sender_name.empty() && c.sender < 0)) return -1;
    for (std::size_t i = 0; i < peers_.size(); ++i) {
      const Peer& p = peers_[i];
      const bool same = c.sender_name.empty() ? p.id == c.sender : p.name == c.sender_name;
      if (same) return static_cast<int>(i);
    }
    Peer p;
    p.id = c.sender;
    p.name = c.sender_name.empty() ? PeerName("#" + std::to_string(c.sender)) : c.sender_name;
    peers_.push_back(p);
    return static_cast<int>(peers_.size() - 1);
  }

  void noteFailure(NumericalFailure failure, double stamp) {
    ++stats_.numerical_failures;
    stats_.last_failure = failure;
    stats_.last_failure_stamp = stamp;
  }

  int id_;
  std::string name_;
  NodeOptions options_;
  std::vector<Peer> peers_;
  NodeStats stats_;
  std::uint32_t slots_ = 0;
  double now_ = -std::numeric_limits<double>::infinity();

 private:
  static inline const PeerCounters kNoCounters{};
};

}  // namespace state
}  // namespace fusion_core
