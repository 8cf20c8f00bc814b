#pragma once
// The interface of one state-fusion node (thesis 3.3.2, Fig. 3-2), the object a ROS nodelet
// per logical sensor adapts: it takes time-stamped control inputs, its sensor's readings and
// the contributions received from its peers, and returns the contributions to broadcast and
// its estimate. K is the dimension of the exchanged state.

#include "fusion_core/state/chi_square.h"
#include "fusion_core/state/external_validation.h"
#include "fusion_core/state/information_contribution.h"
#include "fusion_core/state/state_types.h"
#include "fusion_core/state/vehicle_model.h"

#include <array>
#include <cstdint>
#include <limits>
#include <string>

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
};

// A reading of the node's own sensor. stamp: when the physical sensor observed;
// request_stamp: when the logical sensor asked for it (NaN: no request, e.g. a pushed reading).
struct SensorReading {
  std::uint32_t slot = 0;
  double stamp = 0.0;
  double request_stamp = std::numeric_limits<double>::quiet_NaN();
  MeasurementVector z;
};

enum class ObservationOutcome {
  kValidated,         // updated; a contribution was produced
  kInternalRejected,  // failed the chi-square gate (3.27): prediction kept, nothing sent
  kLate,              // older than its request by more than t_accept
  kObsolete,          // older than the node's last update - epsilon
  kInvalid,           // wrong size or non-finite
};

// Per ordered pair (this receiver, a sender): the columns of the thesis's tables 3-2/3-3.
// Every received contribution ends in exactly one of validated / rejected / obsolete /
// overflow, or is still pending; not received = sender's slots - received.
struct PeerCounters {
  std::uint32_t received = 0;
  std::uint32_t validated = 0;
  std::uint32_t rejected = 0;    // failed external validation, or malformed
  std::uint32_t obsolete = 0;    // stamp < last update - epsilon
  std::uint32_t overflow = 0;    // dropped because the queue was full
  std::uint32_t untestable = 0;  // Rao's S singular (also counted in validated or rejected)
  std::uint32_t slots_seen = 0;  // highest sender slot seen + 1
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

  // Queues a peer's contribution for the next assimilate(). False if dropped (own id,
  // unknown sender, full queue).
  virtual bool receive(const ContributionType& c) = 0;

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
  virtual double stateValue(int i) const = 0;
  virtual double stateCovariance(int i, int j) const = 0;

  const PeerCounters& counters(int sender) const { return counters_[sender]; }
  const NodeStats& stats() const { return stats_; }
  std::uint32_t slots() const { return slots_; }

 protected:
  void noteSlot(std::uint32_t slot) {
    if (slot + 1 > slots_) slots_ = slot + 1;
  }

  int id_;
  std::string name_;
  NodeOptions options_;
  std::array<PeerCounters, kMaxNodes> counters_{};
  NodeStats stats_;
  std::uint32_t slots_ = 0;
};

}  // namespace state
}  // namespace fusion_core
