// The network's judgement of each environment sensor (thesis Ch. 5: the Bayesian network tells
// "whether each sensor is working correctly"): every lambda message a sensor sends is compared,
// cell by cell, with what the rest of the network says about that cell, i.e. the pi message the
// cell would send back to that sensor (A.17: prior times the other sensors' messages). Where both
// are confident (|log ratio| >= confident_log_ratio) the comparison fills the sensor's error
// table against the network (thesis Table 4-1): where the rest says occupied, the sensor hits or
// misses (type I error); where it says free, the sensor agrees or raises a false alarm (type II).
// The two shares are judged apart, because a free-space reading covers many more cells than its
// echo: a biased sonar agrees on most free cells and contradicts only at the walls. Counts fade
// with time_constant_s; a sensor whose miss or false-alarm share exceeds contradiction_threshold
// over at least min_cells compared cells of that kind is flagged (a stuck or biased sonar, a
// miscalibrated camera). A sensor all of whose compared cells of one kind turn contradictory
// (at a steady rate) is flagged within time_constant_s ln(1/(1-threshold)) and cleared within
// time_constant_s ln(1/threshold) once it agrees again (both 3.5 s with the defaults).
// Only cells whose message is new or moved by min_message_change are compared: a sensor whose
// forgetting re-sends its whole local map is judged on what its readings changed, so a repaired
// sensor is cleared by its new readings, not held by its old ones. Time is the caller's (ROS
// time in the nodelet).
#pragma once

#include "fusion_core/environment/global_map.h"
#include "fusion_core/environment/map_patch.h"

#include <cstdint>
#include <string>
#include <vector>

namespace fusion_core::environment {

struct SensorAgreementParams {
  // ln(0.64 / 0.36): an opinion counts once it alone would pass the occupied / free threshold.
  double confident_log_ratio = 0.5754;
  double time_constant_s = 5.0;  // memory of the counts (s)
  // A cell is compared when its message is new or moved by at least this much (log ratio) since
  // the sensor's previous one: what its readings changed, not the cells a patch re-sends because
  // the sensor's slow forgetting touched them (0: every cell of every patch).
  double min_message_change = 0.1;
  double min_cells = 30.0;  // compared cells (decayed) of a kind before it is judged
  // Miss / false-alarm share above which a sensor is flagged: it contradicts the rest more often
  // than it agrees. On the simulated corridor mission the healthy belt misses up to ~33 % of what
  // the rest sees, the turrets ~5 %; the belt reading 0.6 m long or stuck misses ~80 %
  // (test/environment_sensor_judgement.test).
  double contradiction_threshold = 0.5;

  void validate(const std::string& where = "") const;  // throws std::invalid_argument
};

enum class SensorVerdict : std::uint8_t {
  kUnjudged,     // fewer than min_cells compared cells of either kind (alone, or new ground)
  kAgrees,       // judged, neither share above contradiction_threshold
  kContradicts,  // miss or false-alarm share above contradiction_threshold
};

// Decayed counts of compared cells, by what the rest of the network and the sensor say.
struct SensorJudgement {
  std::string sensor;
  double hits = 0.0;                 // rest occupied, sensor occupied
  double misses = 0.0;               // rest occupied, sensor free (type I)
  double rejections = 0.0;           // rest free, sensor free
  double false_alarms = 0.0;         // rest free, sensor occupied (type II)
  std::uint64_t compared_total = 0;  // cells compared since the sensor joined (not decayed)
  double last_time_s = 0.0;
  SensorVerdict verdict = SensorVerdict::kUnjudged;

  double occupiedCompared() const { return hits + misses; }
  double freeCompared() const { return rejections + false_alarms; }
  double compared() const { return occupiedCompared() + freeCompared(); }
  double missShare() const { return occupiedCompared() > 0.0 ? misses / occupiedCompared() : 0.0; }
  double falseAlarmShare() const {
    return freeCompared() > 0.0 ? false_alarms / freeCompared() : 0.0;
  }
  // Contradicting share of all compared cells; 0 when none.
  double contradictionShare() const {
    return compared() > 0.0 ? (misses + false_alarms) / compared() : 0.0;
  }
};

const char* toString(SensorVerdict verdict);

class SensorAgreement {
 public:
  explicit SensorAgreement(const SensorAgreementParams& params = {});

  // Compares `patch` (from `sensor`, about to be applied to `map`) with the rest of the network,
  // at time now_s. Call it before GlobalMap::applyPatch, so the sensor's previous message on a
  // cell is not what it is compared with. Returns the sensor's judgement after the patch.
  const SensorJudgement& assess(const std::string& sensor, const MapPatch& patch,
                                const GlobalMap& map, double now_s);
  // The judgements decayed to now_s (counts fade while a sensor is silent).
  std::vector<SensorJudgement> judgements(double now_s) const;
  void forget(const std::string& sensor);  // a sensor left or was reset

  const SensorAgreementParams& params() const { return params_; }

 private:
  SensorJudgement& judgement(const std::string& sensor);
  SensorJudgement decayed(const SensorJudgement& j, double now_s) const;
  SensorVerdict verdictOf(const SensorJudgement& j) const;

  SensorAgreementParams params_;
  std::vector<SensorJudgement> judgements_;
};

}  // namespace fusion_core::environment
