#pragma once
// The ring of 12 transducers. Each cycle (robot.yaml rate, 1 s: Table 6-2) fires the
// transducers of the observation pattern one after another, evenly spread over the cycle so
// that they do not hear each other:
//   circular     all transducers, in ring order;
//   front_only   those looking within 45 degrees of forward (7 on the thesis robot);
//   alternating  the even-indexed ones in one cycle, the odd-indexed in the next.
// A mode command (range/power, pattern) applies from the next cycle.
// Fault names: sonar_<transducer name> (sonar_belt_03), "sonar_belt" and "sonar"; bias and
// noise in metres.

#include <optional>
#include <vector>

#include "robot_driver/emulation/device_readings.h"
#include "robot_sim/devices/device_context.h"
#include "robot_sim/sensors/sonar_model.h"

namespace robot_sim {

class SonarBelt {
 public:
  using Pattern = robot_driver::emulation::SonarPattern;

  SonarBelt(const RobotDescription& robot, const SonarParameters& parameters, Pattern pattern,
            uint64_t seed);

  void setMode(Pattern pattern, double max_range);
  Pattern pattern() const { return pattern_; }
  double maxRange() const { return parameters_.max_range; }
  // The transducers to fire in the next cycle, in firing order.
  std::vector<uint8_t> nextCycle();
  std::optional<robot_driver::emulation::SonarReading> fire(uint8_t transducer,
                                                            const DeviceContext& context);
  // Pose of a transducer (beam axis) in the map for a robot pose.
  Pose2 transducerPose(uint8_t transducer, const Pose2& robot_pose) const;
  std::size_t size() const { return transducers_.size(); }
  const std::string& faultName(uint8_t transducer) const { return names_[transducer][0]; }

 private:
  std::vector<MountedSensor> transducers_;
  std::vector<std::vector<std::string>> names_;
  SonarParameters parameters_;
  double robot_max_range_;
  Pattern pattern_;
  std::optional<std::pair<Pattern, double>> pending_mode_;
  uint64_t cycle_ = 0;
  RandomStream random_;
  RandomStream fault_random_;
  std::vector<StuckValue<std::pair<double, bool>>> stuck_;
};

}  // namespace robot_sim
