#include "robot_driver/emulation/reading_encoding.h"

#include <cmath>
#include <cstdio>

#include "robot_driver/nmea/sentence.h"
#include "robot_driver/timing/board_clock.h"

namespace robot_driver {
namespace emulation {
namespace {

std::string decimal(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f", value);
  return text;
}

// [0, 360) to 0.1 degree, never printing "360.0".
double wrapDegrees(double deg) {
  if (!std::isfinite(deg)) return 0.0;
  double wrapped = std::fmod(deg, 360.0);
  if (wrapped < 0) wrapped += 360.0;
  return std::round(wrapped * 10.0) / 10.0 >= 360.0 ? 0.0 : wrapped;
}

}  // namespace

uint16_t toMillimetres(double metres) {
  if (!(metres > 0.0)) return 0;  // also NaN
  const double mm = std::round(metres * 1000.0);
  return mm >= 65535.0 ? 65535 : static_cast<uint16_t>(mm);
}

int16_t toMillimetresPerSecond(double metres_per_second) {
  if (std::isnan(metres_per_second)) return 0;
  const double mm = std::round(metres_per_second * 1000.0);
  if (mm >= 32767.0) return 32767;
  if (mm <= -32768.0) return -32768;
  return static_cast<int16_t>(mm);
}

protocol::WheelSample toWheelSample(const WheelReading& r, double clock_offset) {
  protocol::WheelSample m;
  m.time_us = timing::toBoardMicros(r.stamp + clock_offset);
  m.left_count = r.left_count;
  m.right_count = r.right_count;
  m.left_speed_mm_s = toMillimetresPerSecond(r.left_speed);
  m.right_speed_mm_s = toMillimetresPerSecond(r.right_speed);
  return m;
}

protocol::BeltEcho toBeltEcho(const SonarReading& r, double clock_offset) {
  protocol::BeltEcho m;
  m.time_us = timing::toBoardMicros(r.stamp + clock_offset);
  m.transducer = r.transducer;
  m.echo = r.echo;
  m.range_mm = r.echo ? toMillimetres(r.range) : 0;
  return m;
}

protocol::TurretEcho toTurretEcho(const TurretReading& r, const sonar::TurretSteps& steps,
                                  double clock_offset) {
  protocol::TurretEcho m;
  m.time_us = timing::toBoardMicros(r.stamp + clock_offset);
  m.turret = r.turret;
  m.step = steps.stepOf(r.angle);
  m.echo = r.echo;
  for (std::size_t i = 0; i < r.echo.size(); ++i) {
    m.range_mm.push_back(r.echo[i] && i < r.ranges.size() ? toMillimetres(r.ranges[i]) : 0);
  }
  return m;
}

protocol::BeaconRange toBeaconRange(const BeaconReading& r, double clock_offset) {
  protocol::BeaconRange m;
  m.time_us = timing::toBoardMicros(r.stamp + clock_offset);
  m.receiver = r.receiver;
  m.emitter = r.emitter;
  m.valid = r.valid;
  m.range_mm = r.valid ? toMillimetres(r.range) : 0;
  return m;
}

std::string compassSentence(const CompassReading& r, const EmulatorOptions& options) {
  const double sensor = wrapDegrees(r.magnetic_heading_deg);
  switch (options.compass_sentence) {
    case CompassSentence::kHdm:
      return nmea::formatSentence(options.compass_talker + "HDM", {decimal(sensor), "M"});
    case CompassSentence::kHdt:
      return nmea::formatSentence(
          options.compass_talker + "HDT",
          {decimal(wrapDegrees(sensor + options.compass_variation_deg)), "T"});
    case CompassSentence::kHdg:
      break;
  }
  std::string variation, direction;
  if (options.compass_report_variation) {
    variation = decimal(std::fabs(options.compass_variation_deg));
    direction = options.compass_variation_deg < 0 ? "W" : "E";
  }
  return nmea::formatSentence(options.compass_talker + "HDG",
                              {decimal(sensor), "", "", variation, direction});
}

}  // namespace emulation
}  // namespace robot_driver
