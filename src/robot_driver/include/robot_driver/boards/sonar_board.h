#pragma once
// The sonar board: the belt's transducers and the rotating turrets of robot.yaml, as many
// as it lists. Echoes in; belt mode, turret reset and point-to commands out (acknowledged by
// the board). An index or receiver count the description does not have is a rejected frame.

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "robot_driver/boards/board_link.h"
#include "robot_driver/sonar/turret_steps.h"

namespace robot_driver {
namespace boards {

struct SonarBoardConfig {
  double turret_step_deg = 3.0;
  std::size_t belt_transducers = 0;           // robot.yaml sonar_belt.transducers
  std::vector<std::size_t> turret_receivers;  // per turret of robot.yaml, its receivers
  BoardLinkConfig link;
};

struct BeltEcho {
  double stamp = 0.0;
  uint8_t transducer = 0;
  bool echo = false;
  double range = 0.0;  // m
};

struct TurretEcho {
  double stamp = 0.0;
  uint8_t turret = 0;
  double angle = 0.0;         // rad from the turret's zero, counter-clockwise, [0, 2 pi)
  std::vector<bool> echo;     // per receiver, robot.yaml order
  std::vector<double> range;  // m
};

struct TurretPosition {
  double stamp = 0.0;
  uint8_t turret = 0;
  double angle = 0.0;
  bool moving = false;
};

class SonarBoard {
 public:
  struct Outputs {
    std::function<void(const BeltEcho&)> on_belt;
    std::function<void(const TurretEcho&)> on_turret;
    std::function<void(const TurretPosition&)> on_position;
  };

  SonarBoard(const SonarBoardConfig& config, Outputs outputs);

  void onBytes(const uint8_t* data, std::size_t size, double receive_time);

  // Command frames; `sequence` receives the frame's sequence number, to wait for its ACK
  // through acks().
  std::vector<uint8_t> modeCommand(protocol::BeltPattern pattern, double max_range,
                                   uint8_t* sequence);
  std::vector<uint8_t> turretResetCommand(uint8_t turret, uint8_t* sequence);
  // The angle is rounded to the stepper's resolution; `rounded` receives the result.
  std::vector<uint8_t> turretPointCommand(uint8_t turret, double angle, double* rounded,
                                          uint8_t* sequence);
  std::vector<uint8_t> identRequest();

  AckTracker& acks() { return link_.acks(); }
  const sonar::TurretSteps& steps() const { return steps_; }
  LinkStats stats() const { return link_.stats(); }

 private:
  void onFrame(const protocol::Frame& frame, double receive_time);

  bool knownTurret(uint8_t turret, const char* message);

  SonarBoardConfig config_;
  Outputs outputs_;
  sonar::TurretSteps steps_;
  BoardLink link_;
};

}  // namespace boards
}  // namespace robot_driver
