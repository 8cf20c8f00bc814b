#pragma once
// Scheduled sensor faults (config/faults/*.yaml). From `start` to `end` (s of simulated time,
// start inclusive, end exclusive) a fault makes a sensor
//   silent    produce nothing (its board sends no bytes),
//   stuck     repeat the last value it produced before the fault,
//   bias      add `value` to its measurement (SI units: m, rad, m/s; encoder counts),
//   noisy     add Gaussian noise of standard deviation `value`,
// or cuts the network link of a logical sensor's fusion node (`link_cut`, `direction`
// incoming, outgoing or both): the sensor keeps working, and the simulator only announces
// the link state on sim/faults so that the fusion nodes drop the messages (thesis 3.5.2,
// Case 2, Exp. 2).

#include <set>
#include <string>
#include <vector>

namespace robot_sim {

enum class FaultType { kSilent, kStuck, kBias, kNoisy, kLinkCut };
enum class LinkDirection { kBoth, kIncoming, kOutgoing };

const char* toString(FaultType type);
const char* toString(LinkDirection direction);

struct Fault {
  std::string sensor;
  FaultType type = FaultType::kSilent;
  double start = 0.0;
  double end = 0.0;
  double value = 0.0;
  LinkDirection direction = LinkDirection::kBoth;

  bool activeAt(double t) const { return t >= start && t < end; }
};

// The combined effect of the faults active on one sensor at one instant.
struct FaultEffect {
  bool silent = false;
  bool stuck = false;
  double bias = 0.0;
  double noise_stddev = 0.0;
};

struct LinkState {
  std::string name;
  bool incoming_up = true;
  bool outgoing_up = true;
};

class FaultSchedule {
 public:
  FaultSchedule() = default;
  // Throws std::invalid_argument for an empty name, end <= start, a non-finite value, or a
  // negative noise.
  explicit FaultSchedule(std::vector<Fault> faults);
  // Reads a schedule file (a `faults:` list). Throws std::runtime_error naming file and entry.
  static FaultSchedule load(const std::string& path);

  // Throws std::invalid_argument for a fault on a sensor (or link) that does not exist.
  void validate(const std::set<std::string>& sensors, const std::set<std::string>& links) const;

  // Effect on a sensor known by any of `names` (its own name and its groups, e.g.
  // {"sonar_belt_03", "sonar_belt"}).
  FaultEffect effect(const std::vector<std::string>& names, double t) const;
  std::vector<Fault> activeAt(double t) const;
  std::vector<LinkState> links(const std::vector<std::string>& names, double t) const;
  // Every instant at which some fault starts or ends, sorted, without duplicates.
  std::vector<double> transitions() const;
  const std::vector<Fault>& faults() const { return faults_; }

 private:
  std::vector<Fault> faults_;
};

// Holds a sensor's last good value while it is stuck.
template <typename T>
class StuckValue {
 public:
  // Returns the value to report: the held one while stuck, else `value` (which is kept).
  T apply(bool stuck, const T& value) {
    if (stuck && held_) return last_;
    last_ = value;
    held_ = true;
    return value;
  }

 private:
  T last_{};
  bool held_ = false;
};

}  // namespace robot_sim
