#pragma once
// Byte-exact emulators of the robot's four serial devices, one pseudo-terminal each:
// the motor/encoder board, the sonar board and the beacon board speak the board frame
// protocol (doc/board_protocol.md), the compass speaks NMEA 0183. The simulator (or a test)
// hands readings in through the ReadingSink interface and calls poll() regularly; the real
// driver opens devicePath(board) and cannot tell the difference from the hardware.
//
// Thread safety: every member may be called from any thread. Listener callbacks run inside
// poll(), on the caller's thread, with no internal lock held, so a listener may call back
// into the emulators (e.g. answer a turret command with a reading).

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "robot_driver/emulation/device_readings.h"

namespace robot_driver {
namespace emulation {

enum class Board : uint8_t { kEncoders = 0, kCompass = 1, kSonar = 2, kBeacons = 3 };
constexpr std::array<Board, 4> kAllBoards = {Board::kEncoders, Board::kCompass, Board::kSonar,
                                             Board::kBeacons};
const char* boardName(Board board);  // "encoders", "compass", "sonar", "beacons"

enum class CompassSentence : uint8_t { kHdg = 0, kHdm = 1, kHdt = 2 };

struct EmulatorOptions {
  // Symbolic links to create to each board's pty (e.g. /tmp/robot/encoders), so a driver
  // launched with fixed port names finds the emulators. Removed on destruction.
  std::map<Board, std::string> links;
  // Compass: talker and sentence it emits. HDG carries the sensor heading; HDM prints the
  // same value as magnetic heading; HDT adds compass_variation_deg (east positive).
  std::string compass_talker = "HC";
  CompassSentence compass_sentence = CompassSentence::kHdg;
  double compass_variation_deg = 0.0;
  bool compass_report_variation = false;  // HDG: fill the variation fields
  // Sonar board: stepper resolution of the turrets (robot.yaml turrets.step_deg) and their
  // number (robot.yaml turrets.units); a command to another turret is refused (status 1).
  double turret_step_deg = 3.0;
  std::size_t turrets = 0;
  // Seconds added to reading stamps before they become board clock values, to emulate a
  // board clock that is not the host's (the driver must estimate the offset).
  double board_clock_offset = 0.0;
  // Bytes held per board for a driver that does not read; older bytes are dropped beyond.
  std::size_t max_pending_bytes = 64 * 1024;
  uint8_t firmware_major = 1;
  uint8_t firmware_minor = 0;
  // The time now, in the readings' time base (e.g. the simulator's clock). Answers the
  // boards send on their own (IDENT, turret positions) carry it as board time; the driver
  // uses IDENT answers to synchronise its clock estimate. Unset: the latest reading's stamp.
  // Called by poll() before it takes its lock.
  std::function<double()> clock;
};

struct BoardStats {
  uint64_t messages_sent = 0;      // frames or sentences queued for the driver
  uint64_t bytes_written = 0;      // bytes the driver's side accepted
  uint64_t bytes_dropped = 0;      // bytes dropped because the driver did not read
  uint64_t bytes_received = 0;     // bytes the driver sent
  uint64_t commands = 0;           // valid commands passed to the listener
  uint64_t rejected_commands = 0;  // bad frames or parameters from the driver
};

class BoardEmulators : public ReadingSink {
 public:
  explicit BoardEmulators(BoardCommandListener* listener = nullptr, EmulatorOptions options = {});
  ~BoardEmulators() override;
  BoardEmulators(const BoardEmulators&) = delete;
  BoardEmulators& operator=(const BoardEmulators&) = delete;

  // The device the driver opens for `board`, e.g. /dev/pts/7.
  std::string devicePath(Board board) const;
  void setListener(BoardCommandListener* listener);

  // ReadingSink: encode the reading as the device would and queue it for the next poll().
  void onWheels(const WheelReading& reading) override;
  void onCompass(const CompassReading& reading) override;
  void onSonar(const SonarReading& reading) override;
  void onTurret(const TurretReading& reading) override;
  void onBeacon(const BeaconReading& reading) override;

  // Non-blocking: reads the driver's commands, passes the valid ones to the listener, then
  // writes the pending bytes with the boards' answers (so the listener has seen a command
  // before the driver can see its acknowledgement). Call it at least as often as the
  // fastest device produces readings (e.g. 100 Hz).
  void poll();

  // Queues raw bytes on a board's stream, for fault injection (corrupted frames, bad NMEA).
  void injectBytes(Board board, const std::vector<uint8_t>& bytes);
  void injectBytes(Board board, const std::string& text);

  BoardStats stats(Board board) const;
  // Bytes of `board` the driver has not read yet (queued, or waiting in the pty).
  std::size_t unreadBytes(Board board) const;
  // Queues an IDENT answer on a framed board with the board time now (options.clock), as a
  // board that announces itself: a driver whose board clocks run on ROS time learns how far
  // ROS time has got from it. The simulator sends one before each compass sentence.
  void announceTime(Board board);
  // While held, poll() leaves a board's bytes queued (to order the boards' output).
  void hold(Board board, bool held);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace emulation
}  // namespace robot_driver
