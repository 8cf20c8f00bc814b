#pragma once
// The heading sentences of a magnetic compass (talker HC):
//   $--HDG,x.x,z.z,a,r.r,a*hh  sensor heading; deviation, E/W; variation, E/W
//   $--HDM,x.x,M*hh            magnetic heading
//   $--HDT,x.x,T*hh            true heading
// Deviation and variation fields may be empty (unknown). Extra trailing fields, which later
// revisions of the standard may append, are ignored as NMEA 0183 asks of listeners.

#include <cstdint>
#include <optional>
#include <string_view>

#include "robot_driver/nmea/sentence.h"

namespace robot_driver {
namespace nmea {

enum class HeadingKind : uint8_t { kHdg, kHdm, kHdt };
const char* headingKindName(HeadingKind kind);  // "HDG", "HDM", "HDT"
std::optional<HeadingKind> headingKindFromFormatter(std::string_view formatter);

struct HeadingSentence {
  HeadingKind kind = HeadingKind::kHdg;
  double heading_deg = 0.0;             // [0, 360), clockwise from north (sensor, magnetic or true)
  std::optional<double> deviation_deg;  // HDG only; east positive
  std::optional<double> variation_deg;  // HDG only; east positive
};

enum class HeadingError : uint8_t {
  kNotHeading,     // formatter is not HDG, HDM or HDT
  kMissingFields,  // fewer fields than the sentence defines
  kEmptyHeading,   // the heading field is empty (sensor has no valid heading)
  kBadNumber,      // a field is not an NMEA decimal number
  kOutOfRange,     // heading outside [0, 360], deviation or variation above 180
  kBadDirection,   // E/W indicator missing or not E or W
  kBadReference,   // HDM not marked 'M', HDT not marked 'T'
};
const char* headingErrorName(HeadingError error);

struct HeadingResult {
  std::optional<HeadingSentence> heading;
  HeadingError error = HeadingError::kNotHeading;
};

HeadingResult parseHeading(const Sentence& sentence);

// Strict NMEA decimal: [-]digits[.digits] or [-].digits; no exponent, spaces, NaN or inf.
std::optional<double> parseDecimal(std::string_view text);

}  // namespace nmea
}  // namespace robot_driver
