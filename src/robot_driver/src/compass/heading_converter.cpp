#include "robot_driver/compass/heading_converter.h"

#include <cmath>

namespace robot_driver {
namespace compass {
namespace {

double pick(const std::optional<double>& from_sentence, double from_config,
            CorrectionSource source) {
  if (source == CorrectionSource::kConfiguration || !from_sentence) return from_config;
  return *from_sentence;
}

}  // namespace

double enuYawFromHeading(double true_heading_deg) {
  double yaw = std::remainder(M_PI / 2.0 - true_heading_deg * M_PI / 180.0, 2.0 * M_PI);
  if (yaw <= -M_PI) yaw += 2.0 * M_PI;  // remainder gives [-pi, pi]; REP-103 wants (-pi, pi]
  return yaw;
}

double headingFromEnuYaw(double yaw) { return wrap360(90.0 - yaw * 180.0 / M_PI); }

Heading convert(const nmea::HeadingSentence& sentence, const ConverterConfig& config) {
  Heading h;
  h.kind = sentence.kind;
  const double variation =
      pick(sentence.variation_deg, config.variation_deg, config.variation_source);
  switch (sentence.kind) {
    case nmea::HeadingKind::kHdg: {
      h.sensor_deg = sentence.heading_deg;
      const double deviation =
          pick(sentence.deviation_deg, config.deviation.deviation(h.sensor_deg),
               config.deviation_source);
      h.magnetic_deg = wrap360(h.sensor_deg + deviation);
      h.true_deg = wrap360(h.magnetic_deg + variation);
      break;
    }
    case nmea::HeadingKind::kHdm:
      if (config.hdm_is_deviation_corrected) {
        h.magnetic_deg = sentence.heading_deg;
        h.sensor_deg = config.deviation.sensorFromMagnetic(h.magnetic_deg);
      } else {
        h.sensor_deg = sentence.heading_deg;
        h.magnetic_deg = config.deviation.magneticFromSensor(h.sensor_deg);
      }
      h.true_deg = wrap360(h.magnetic_deg + variation);
      break;
    case nmea::HeadingKind::kHdt:
      h.true_deg = sentence.heading_deg;
      h.magnetic_deg = wrap360(h.true_deg - config.variation_deg);
      h.sensor_deg = config.deviation.sensorFromMagnetic(h.magnetic_deg);
      break;
  }
  h.yaw = enuYawFromHeading(h.true_deg);
  h.yaw_variance = config.yaw_stddev * config.yaw_stddev;
  return h;
}

}  // namespace compass
}  // namespace robot_driver
