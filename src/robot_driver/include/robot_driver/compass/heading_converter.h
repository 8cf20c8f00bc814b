#pragma once
// From what the compass says to the robot's yaw:
//   sensor heading --deviation--> magnetic heading --variation--> true heading --> ENU yaw
// Headings are clockwise from north in degrees (NMEA); yaw is REP-103, counter-clockwise
// from east (x) in radians, yaw = pi/2 - true_heading, wrapped into (-pi, pi].

#include <optional>

#include "robot_driver/compass/deviation_table.h"
#include "robot_driver/nmea/heading_sentence.h"

namespace robot_driver {
namespace compass {

// Where deviation and variation come from. kAuto: the HDG sentence's own fields when the
// compass fills them, else the configuration.
enum class CorrectionSource { kAuto, kConfiguration, kSentence };

struct ConverterConfig {
  DeviationTable deviation;
  double variation_deg = 0.0;  // magnetic declination at the site, east positive
  CorrectionSource deviation_source = CorrectionSource::kAuto;
  CorrectionSource variation_source = CorrectionSource::kAuto;
  // HDM is by definition deviation-corrected, but many compasses print the raw sensor
  // heading in it; false applies the deviation table to HDM too.
  bool hdm_is_deviation_corrected = false;
  double yaw_stddev = 0.0175;  // rad; Table 6-1's compass R (1 degree)
};

struct Heading {
  nmea::HeadingKind kind = nmea::HeadingKind::kHdg;
  double sensor_deg = 0.0;
  double magnetic_deg = 0.0;
  double true_deg = 0.0;
  double yaw = 0.0;  // rad, ENU, (-pi, pi]
  double yaw_variance = 0.0;
};

// Heading from a parsed sentence. kSentence sources with an HDG that leaves the field empty
// fall back to the configuration, which is then the only information there is.
Heading convert(const nmea::HeadingSentence& sentence, const ConverterConfig& config);

// REP-103 yaw (rad, (-pi, pi]) of a true heading (deg clockwise from north), and back.
double enuYawFromHeading(double true_heading_deg);
double headingFromEnuYaw(double yaw);

}  // namespace compass
}  // namespace robot_driver
