// The compass's byte stream: line assembly, sentence and heading parsing, conversion to yaw.
// Oracles: a sentence is accepted only if its checksum, recomputed here, matches; a valid
// heading sentence with one character or its checksum changed is never accepted, neither
// by the parser nor by the compass device; headings stay in range.
#include <cmath>
#include <string>
#include <string_view>

#include "fuzz_checks.h"
#include "robot_driver/boards/compass_device.h"
#include "robot_driver/nmea/heading_sentence.h"
#include "robot_driver/nmea/line_assembler.h"
#include "robot_driver/nmea/sentence.h"

using namespace robot_driver;

namespace {

fuzz::Tally tally("nmea");

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// True if `line` is '$' body '*' hh (optionally <CR><LF>) with hh the XOR of body.
bool referenceChecksumOk(std::string_view line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  if (line.size() < 4 || line.front() != '$') return false;
  const std::size_t star = line.find('*');
  if (star == std::string_view::npos || star + 3 != line.size()) return false;
  const int hi = hexDigit(line[star + 1]), lo = hexDigit(line[star + 2]);
  if (hi < 0 || lo < 0) return false;
  unsigned sum = 0;
  for (std::size_t i = 1; i < star; ++i) sum ^= static_cast<unsigned char>(line[i]);
  return sum == unsigned(hi * 16 + lo);
}

std::string withChecksum(const std::string& body, unsigned sum) {
  static const char* hex = "0123456789ABCDEF";
  return "$" + body + "*" + hex[(sum >> 4) & 0xF] + hex[sum & 0xF] + "\r\n";
}

unsigned xorOf(const std::string& body) {
  unsigned sum = 0;
  for (char c : body) sum ^= static_cast<unsigned char>(c);
  return sum;
}

boards::CompassConfig deviceConfig(bool require_checksum) {
  boards::CompassConfig config;
  config.talkers = {};
  config.require_checksum = require_checksum;
  config.conversion.variation_deg = -3.5;
  config.conversion.deviation = compass::DeviationTable({{0.0, 2.0}, {90.0, -1.5}, {200.0, 4.0}});
  return config;
}

uint64_t headingsFrom(const std::string& text, bool require_checksum) {
  boards::CompassDevice device(deviceConfig(require_checksum), {});
  device.onBytes(reinterpret_cast<const uint8_t*>(text.data()), text.size(), 1000.0);
  return device.stats().headings;
}

bool parsedAtAll(const std::string& text) {
  return nmea::parseSentence(text, true).sentence || nmea::parseSentence(text, false).sentence;
}

// A valid HDG sentence from input bytes, then corrupted once: one body character replaced
// by another printable one, or the checksum replaced by another value.
void checkCorruptedSentence(const uint8_t* data, std::size_t size) {
  if (size < 6) return;
  char field[16];
  std::snprintf(field, sizeof(field), "%.1f", (data[0] | (data[1] << 8)) % 3600 * 0.1);
  const std::string body = std::string("HCHDG,") + field + ",1.5,E,3.0,W";
  const std::string good = withChecksum(body, xorOf(body));
  fuzz::require(headingsFrom(good, true) == 1, "valid heading sentence not accepted");
  std::string bad;
  if (data[2] & 1) {
    std::string changed = body;
    const std::size_t at = data[3] % changed.size();
    char c = static_cast<char>(0x20 + data[4] % 95);
    // '*' would move the checksum and '$' start a new sentence: not a corruption of this one.
    if (c == '*' || c == '$' || c == changed[at]) c = (changed[at] == '#') ? '%' : '#';
    changed[at] = c;
    bad = withChecksum(changed, xorOf(body));
  } else {
    bad = withChecksum(body, xorOf(body) ^ (1u + data[5] % 255u));
  }
  ++tally.corrupted_offered;
  const bool accepted =
      parsedAtAll(bad) || headingsFrom(bad, true) != 0 || headingsFrom(bad, false) != 0;
  if (accepted) ++tally.corrupted_accepted;
  fuzz::require(!accepted, "sentence with a bad checksum accepted");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  ++tally.inputs;
  // The stream (the input after its chunk-size byte) as one sentence, strict and lenient.
  const std::vector<uint8_t> stream = fuzz::streamOf(data, size);
  const std::string text(stream.begin(), stream.end());
  for (bool strict : {true, false}) {
    const nmea::SentenceResult s = nmea::parseSentence(text, strict);
    if (s.sentence) {
      if (strict || s.sentence->has_checksum) {
        fuzz::require(referenceChecksumOk(text), "sentence accepted with a bad checksum");
        if (strict) ++tally.valid;
      }
      const nmea::HeadingResult h = nmea::parseHeading(*s.sentence);
      if (h.heading) {
        fuzz::require(h.heading->heading_deg >= 0.0 && h.heading->heading_deg < 360.0,
                      "heading in [0, 360)");
      }
    } else if (strict) {
      ++tally.invalid_rejected;
    }
  }
  // And as a stream through the driver's compass device (checksums required): it sees the
  // lines the assembler cuts, and publishes at most one heading per line whose checksum
  // the reference accepts.
  boards::CompassDevice device(deviceConfig(true), [](const boards::CompassOutput& out) {
    const compass::Heading& h = out.heading;
    for (double deg : {h.sensor_deg, h.magnetic_deg, h.true_deg}) {
      fuzz::require(fuzz::finite(deg) && deg >= 0.0 && deg < 360.0, "headings in [0, 360)");
    }
    fuzz::require(fuzz::finite(h.yaw) && h.yaw > -M_PI && h.yaw <= M_PI, "yaw in (-pi, pi]");
  });
  uint64_t lines = 0, checksum_ok = 0;
  nmea::LineAssembler assembler(
      [&](const std::string& line, double) {
        ++lines;
        if (referenceChecksumOk(line)) ++checksum_ok;
      },
      [](nmea::LineError) {});
  fuzz::feedInChunks(data, size, [&](const uint8_t* d, std::size_t n, double t) {
    device.onBytes(d, n, t);
    assembler.feed(d, n, t);
  });
  const boards::CompassStats stats = device.stats();
  fuzz::require(stats.sentences == lines, "device and assembler disagree on lines");
  fuzz::require(stats.headings <= checksum_ok, "heading from a sentence with a bad checksum");
  checkCorruptedSentence(data, size);
  return 0;
}
