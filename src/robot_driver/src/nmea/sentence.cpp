#include "robot_driver/nmea/sentence.h"

#include <cstdio>

namespace robot_driver {
namespace nmea {
namespace {

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

bool isAddressChar(char c) { return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }

// NMEA 0183 reserves these; they never appear inside a field.
bool isReserved(char c) { return c == '$' || c == '!' || c == '*' || c == '\\' || c == '~'; }

}  // namespace

uint8_t checksum(std::string_view body) {
  uint8_t sum = 0;
  for (char c : body) sum = static_cast<uint8_t>(sum ^ static_cast<uint8_t>(c));
  return sum;
}

std::string formatSentence(std::string_view address, const std::vector<std::string>& fields) {
  std::string body(address);
  for (const auto& f : fields) {
    body += ',';
    body += f;
  }
  char tail[8];
  std::snprintf(tail, sizeof(tail), "*%02X\r\n", checksum(body));
  return "$" + body + tail;
}

const char* sentenceErrorName(SentenceError error) {
  switch (error) {
    case SentenceError::kMissingStart:
      return "missing '$'";
    case SentenceError::kBadCharacter:
      return "bad character";
    case SentenceError::kMissingChecksum:
      return "missing checksum";
    case SentenceError::kMalformedChecksum:
      return "malformed checksum";
    case SentenceError::kBadChecksum:
      return "bad checksum";
    case SentenceError::kBadAddress:
      return "bad address field";
  }
  return "unknown sentence error";
}

SentenceResult parseSentence(std::string_view line, bool require_checksum) {
  SentenceResult result;
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  if (line.empty() || line.front() != '$') {
    result.error = SentenceError::kMissingStart;
    return result;
  }
  line.remove_prefix(1);

  std::string_view body = line;
  const std::size_t star = line.find('*');
  bool has_checksum = false;
  if (star != std::string_view::npos) {
    body = line.substr(0, star);
    const std::string_view hex = line.substr(star + 1);
    if (hex.size() != 2 || hexValue(hex[0]) < 0 || hexValue(hex[1]) < 0) {
      result.error = SentenceError::kMalformedChecksum;
      return result;
    }
    has_checksum = true;
  }
  for (char c : body) {
    if (c < 0x20 || c > 0x7E || isReserved(c)) {
      result.error = SentenceError::kBadCharacter;
      return result;
    }
  }
  if (has_checksum) {
    const int expected = hexValue(line[star + 1]) * 16 + hexValue(line[star + 2]);
    if (checksum(body) != expected) {
      result.error = SentenceError::kBadChecksum;
      return result;
    }
  } else if (require_checksum) {
    result.error = SentenceError::kMissingChecksum;
    return result;
  }

  Sentence s;
  s.has_checksum = has_checksum;
  const std::size_t comma = body.find(',');
  const std::string_view address = body.substr(0, comma);
  for (char c : address) {
    if (!isAddressChar(c)) {
      result.error = SentenceError::kBadAddress;
      return result;
    }
  }
  if (address.size() >= 2 && address.front() == 'P') {
    s.proprietary = true;
    s.formatter = std::string(address.substr(1, 3));
  } else if (address.size() == 5) {
    s.talker = std::string(address.substr(0, 2));
    s.formatter = std::string(address.substr(2));
  } else {
    result.error = SentenceError::kBadAddress;
    return result;
  }
  if (comma != std::string_view::npos) {
    std::string_view rest = body.substr(comma + 1);
    while (true) {
      const std::size_t next = rest.find(',');
      s.fields.emplace_back(rest.substr(0, next));
      if (next == std::string_view::npos) break;
      rest.remove_prefix(next + 1);
    }
  }
  result.sentence = std::move(s);
  return result;
}

}  // namespace nmea
}  // namespace robot_driver
