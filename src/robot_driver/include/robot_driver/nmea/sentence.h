#pragma once
// NMEA 0183 sentences: "$" address "," fields "*" hh, at most 82 characters with <CR><LF>.
// The checksum hh is the XOR of every character strictly between '$' and '*', written as
// two hex digits (upper case on output; either case accepted on input).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace robot_driver {
namespace nmea {

constexpr std::size_t kMaxSentenceLength = 82;  // '$' .. <CR><LF> inclusive

uint8_t checksum(std::string_view body);

// "$" + address + "," + fields joined by "," + "*hh\r\n". address is e.g. "HCHDG".
std::string formatSentence(std::string_view address, const std::vector<std::string>& fields);

enum class SentenceError : uint8_t {
  kMissingStart,       // does not begin with '$'
  kBadCharacter,       // non-printable or reserved character
  kMissingChecksum,    // no "*hh" and checksums are required
  kMalformedChecksum,  // "*" not followed by exactly two hex digits
  kBadChecksum,        // checksum mismatch
  kBadAddress,         // address is not talker(2) + formatter(3) or P + manufacturer
};
const char* sentenceErrorName(SentenceError error);

struct Sentence {
  std::string talker;     // "HC"; empty for proprietary sentences
  std::string formatter;  // "HDG"; the manufacturer code for proprietary ones
  bool proprietary = false;
  bool has_checksum = false;
  std::vector<std::string> fields;  // data fields after the address, possibly empty strings
};

struct SentenceResult {
  std::optional<Sentence> sentence;
  SentenceError error = SentenceError::kMissingStart;
};

// Parses one sentence; `line` may or may not carry its trailing <CR><LF>.
SentenceResult parseSentence(std::string_view line, bool require_checksum = true);

}  // namespace nmea
}  // namespace robot_driver
