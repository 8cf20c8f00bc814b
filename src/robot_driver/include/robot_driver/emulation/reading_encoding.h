#pragma once
// How each board turns a reading into the fields of its frame or sentence: unit conversion,
// saturation of out-of-range values and clock encoding, shared by the emulators and tests.

#include <cstdint>
#include <string>

#include "robot_driver/emulation/board_emulators.h"
#include "robot_driver/emulation/device_readings.h"
#include "robot_driver/protocol/board_messages.h"
#include "robot_driver/sonar/turret_steps.h"

namespace robot_driver {
namespace emulation {

// Metres to the protocol's unsigned millimetres, saturated to [0, 65535]; NaN gives 0.
uint16_t toMillimetres(double metres);
// m/s to signed mm/s, saturated to the int16 range; NaN gives 0.
int16_t toMillimetresPerSecond(double metres_per_second);

protocol::WheelSample toWheelSample(const WheelReading& r, double clock_offset);
protocol::BeltEcho toBeltEcho(const SonarReading& r, double clock_offset);
protocol::TurretEcho toTurretEcho(const TurretReading& r, const sonar::TurretSteps& steps,
                                  double clock_offset);
protocol::BeaconRange toBeaconRange(const BeaconReading& r, double clock_offset);
// The compass's NMEA sentence with <CR><LF>, heading printed to 0.1 degree.
std::string compassSentence(const CompassReading& r, const EmulatorOptions& options);

}  // namespace emulation
}  // namespace robot_driver
