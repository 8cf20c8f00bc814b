#include "robot_driver/nmea/heading_sentence.h"

#include <charconv>
#include <cmath>
#include <string>

namespace robot_driver {
namespace nmea {
namespace {

// Some compasses pad empty fields with spaces ("$HCHDG,338.9, , ,0.7,W*3D").
std::string_view trimSpaces(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

HeadingResult fail(HeadingError error) {
  HeadingResult r;
  r.error = error;
  return r;
}

// Parses an optional magnitude + E/W pair into a signed value (east positive). Both empty:
// unknown. A value without a direction is ambiguous and rejected; a lone direction letter
// (some devices always print it) is treated as unknown.
std::optional<HeadingError> parseSigned(std::string_view value, std::string_view direction,
                                        std::optional<double>* out) {
  out->reset();
  value = trimSpaces(value);
  direction = trimSpaces(direction);
  if (value.empty()) {
    if (direction.empty() || direction == "E" || direction == "W") return std::nullopt;
    return HeadingError::kBadDirection;
  }
  const std::optional<double> magnitude = parseDecimal(value);
  if (!magnitude) return HeadingError::kBadNumber;
  if (*magnitude < 0.0 || *magnitude > 180.0) return HeadingError::kOutOfRange;
  if (direction == "E") {
    *out = *magnitude;
  } else if (direction == "W") {
    *out = -*magnitude;
  } else {
    return HeadingError::kBadDirection;
  }
  return std::nullopt;
}

}  // namespace

const char* headingKindName(HeadingKind kind) {
  switch (kind) {
    case HeadingKind::kHdg:
      return "HDG";
    case HeadingKind::kHdm:
      return "HDM";
    case HeadingKind::kHdt:
      return "HDT";
  }
  return "?";
}

std::optional<HeadingKind> headingKindFromFormatter(std::string_view formatter) {
  if (formatter == "HDG") return HeadingKind::kHdg;
  if (formatter == "HDM") return HeadingKind::kHdm;
  if (formatter == "HDT") return HeadingKind::kHdt;
  return std::nullopt;
}

const char* headingErrorName(HeadingError error) {
  switch (error) {
    case HeadingError::kNotHeading:
      return "not a heading sentence";
    case HeadingError::kMissingFields:
      return "missing fields";
    case HeadingError::kEmptyHeading:
      return "empty heading";
    case HeadingError::kBadNumber:
      return "bad number";
    case HeadingError::kOutOfRange:
      return "value out of range";
    case HeadingError::kBadDirection:
      return "bad E/W indicator";
    case HeadingError::kBadReference:
      return "bad reference indicator";
  }
  return "unknown heading error";
}

std::optional<double> parseDecimal(std::string_view text) {
  std::size_t i = 0;
  if (i < text.size() && text[i] == '-') ++i;
  std::size_t digits = 0;
  bool point = false;
  for (; i < text.size(); ++i) {
    if (text[i] >= '0' && text[i] <= '9') {
      ++digits;
    } else if (text[i] == '.' && !point) {
      point = true;
    } else {
      return std::nullopt;
    }
  }
  if (digits == 0) return std::nullopt;
  double value = 0.0;
  // from_chars is locale-independent, unlike strtod; it rejects a leading '+' and a bare '.'
  // is excluded above, so the syntax checked here is exactly what it accepts.
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

HeadingResult parseHeading(const Sentence& sentence) {
  if (sentence.proprietary) return fail(HeadingError::kNotHeading);
  const std::optional<HeadingKind> kind = headingKindFromFormatter(sentence.formatter);
  if (!kind) return fail(HeadingError::kNotHeading);
  const std::size_t needed = *kind == HeadingKind::kHdg ? 5 : 2;
  const auto& f = sentence.fields;
  if (f.size() < needed) return fail(HeadingError::kMissingFields);

  HeadingSentence h;
  h.kind = *kind;
  const std::string_view heading_field = trimSpaces(f[0]);
  if (heading_field.empty()) return fail(HeadingError::kEmptyHeading);
  const std::optional<double> heading = parseDecimal(heading_field);
  if (!heading) return fail(HeadingError::kBadNumber);
  if (*heading < 0.0 || *heading > 360.0) return fail(HeadingError::kOutOfRange);
  h.heading_deg = *heading >= 360.0 ? 0.0 : *heading + 0.0;  // + 0.0 turns -0 into 0

  if (*kind == HeadingKind::kHdg) {
    if (auto e = parseSigned(f[1], f[2], &h.deviation_deg)) return fail(*e);
    if (auto e = parseSigned(f[3], f[4], &h.variation_deg)) return fail(*e);
  } else {
    const char* reference = *kind == HeadingKind::kHdm ? "M" : "T";
    const std::string_view marker = trimSpaces(f[1]);
    if (!marker.empty() && marker != reference) return fail(HeadingError::kBadReference);
  }
  HeadingResult r;
  r.heading = h;
  return r;
}

}  // namespace nmea
}  // namespace robot_driver
