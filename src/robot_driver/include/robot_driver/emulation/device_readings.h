#pragma once
// The contract between the simulator (robot_sim) and the board emulators of this package.
//
// The simulator computes what every physical device measures and hands it to a ReadingSink.
// The board emulators are one ReadingSink: they encode each reading as that device's bytes on
// a pseudo-terminal (NMEA 0183 for the compass, the board frame protocol for the others), so
// the real driver code reads them. The simulator's direct mode is another ReadingSink that
// publishes the driver's ROS topics itself. Commands the driver sends to the boards come back
// to the simulator through a BoardCommandListener.
//
// Units are SI; angles in radians unless a name says otherwise; stamps are seconds of
// simulated (or ROS) time. No ROS types, so both sides can be tested without ROS.

#include <cstdint>
#include <vector>

namespace robot_driver {
namespace emulation {

// HCTL-2020 counters and dynamo tachogenerators of both wheels at one instant.
struct WheelReading {
  double stamp = 0.0;
  uint16_t left_count = 0;  // raw 16-bit counter value
  uint16_t right_count = 0;
  double left_speed = 0.0;  // dynamo wheel-rim speed, m/s, forward positive
  double right_speed = 0.0;
};

// What the Azimuth 314AC sends once a second: the sensor's heading from magnetic north,
// clockwise, in degrees, with its own lag and deviation errors already in it.
struct CompassReading {
  double stamp = 0.0;
  double magnetic_heading_deg = 0.0;  // [0, 360)
};

// One reading of one belt transducer.
struct SonarReading {
  double stamp = 0.0;
  uint8_t transducer = 0;  // index into robot.yaml sonar_belt.transducers
  double range = 0.0;      // m, meaningful when echo is true
  bool echo = false;       // false: no echo within the configured maximum range
};

// One firing of a turret: its emitter fires along `angle`, its receivers listen (three on
// the thesis's triaural turrets).
struct TurretReading {
  double stamp = 0.0;
  uint8_t turret = 0;          // index into robot.yaml turrets.units
  double angle = 0.0;          // rad from the turret's zero, counter-clockwise
  std::vector<double> ranges;  // m, one per receiver in robot.yaml order
  std::vector<bool> echo;      // as many as ranges
};

// Range from one robot-mounted beacon receiver to one fixed emitter.
struct BeaconReading {
  double stamp = 0.0;
  uint8_t receiver = 0;  // index into robot.yaml beacon_receivers.units
  uint8_t emitter = 0;   // index into the emitter list (YAML)
  double range = 0.0;    // m
  bool valid = false;    // false: occluded or no signal
};

class ReadingSink {
 public:
  virtual ~ReadingSink() = default;
  virtual void onWheels(const WheelReading& reading) = 0;
  virtual void onCompass(const CompassReading& reading) = 0;
  virtual void onSonar(const SonarReading& reading) = 0;
  virtual void onTurret(const TurretReading& reading) = 0;
  virtual void onBeacon(const BeaconReading& reading) = 0;
};

// Belt observation patterns (thesis Ch. 6 "modo de observación").
enum class SonarPattern : uint8_t { kFrontOnly = 0, kCircular = 1, kAlternating = 2 };

// Commands the driver sends to the boards, as the emulators decode them.
class BoardCommandListener {
 public:
  virtual ~BoardCommandListener() = default;
  virtual void onWheelSpeeds(double left, double right) = 0;  // m/s
  // max_range (m) is the belt's range/power setting ("modo de funcionamiento").
  virtual void onSonarMode(SonarPattern pattern, double max_range) = 0;
  virtual void onTurretReset(uint8_t turret) = 0;
  virtual void onTurretPointTo(uint8_t turret, double angle) = 0;  // rad
};

}  // namespace emulation
}  // namespace robot_driver
