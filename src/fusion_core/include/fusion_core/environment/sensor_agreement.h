// The network's judgement of each environment sensor (thesis Ch. 5: the Bayesian network tells
// "whether each sensor is working correctly"): every lambda message a sensor sends is compared,
// cell by cell, with what the rest of the network says about that cell, i.e. the pi message the
// cell would send back to that sensor (A.17: prior times the other sensors' messages). Where both
// are confident (|log ratio| >= confident_log_ratio) they agree when they point the same way
// (occupied / free). Agreeing and contradicting cells are counted with an exponential memory of
// time_constant_s; a sensor whose contradicting share exceeds contradiction_threshold over at
// least min_cells compared cells is flagged (a stuck or biased sonar, a miscalibrated camera).
// Time is the caller's (ROS time in the nodelet); no allocation per patch once sensors are known.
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
  double time_constant_s = 5.0;         // memory of the counts (s)
  double min_cells = 30.0;              // compared cells (decayed) before a verdict
  double contradiction_threshold = 0.5;  // contradicting share above which a sensor is flagged

  void validate(const std::string& where = "") const;  // throws std::invalid_argument
};

enum class SensorVerdict : std::uint8_t {
  kUnjudged,     // fewer than min_cells compared cells (e.g. alone, or seeing only new ground)
  kAgrees,       // contradicting share <= contradiction_threshold
  kContradicts,  // contradicting share > contradiction_threshold
};

struct SensorJudgement {
  std::string sensor;
  double agreeing = 0.0;       // decayed counts of compared cells
  double contradicting = 0.0;
  std::uint64_t compared_total = 0;  // cells compared since the sensor joined (not decayed)
  double last_time_s = 0.0;
  SensorVerdict verdict = SensorVerdict::kUnjudged;

  double compared() const { return agreeing + contradicting; }
  // Contradicting share of the compared cells; 0 when none.
  double contradictionShare() const {
    return compared() > 0.0 ? contradicting / compared() : 0.0;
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
