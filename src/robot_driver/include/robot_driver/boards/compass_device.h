#pragma once
// The Azimuth 314AC on its serial line: NMEA 0183 bytes in, headings out. Sentences from
// talkers or of types the driver does not use are ignored and counted; malformed ones are
// rejected and counted by reason.

#include <functional>
#include <set>
#include <string>

#include "robot_driver/compass/heading_converter.h"
#include "robot_driver/diagnostics/event_counter.h"
#include "robot_driver/nmea/line_assembler.h"

namespace robot_driver {
namespace boards {

struct CompassConfig {
  compass::ConverterConfig conversion;
  std::set<std::string> talkers = {"HC"};  // empty: any talker
  std::set<nmea::HeadingKind> sentences = {nmea::HeadingKind::kHdg, nmea::HeadingKind::kHdm,
                                           nmea::HeadingKind::kHdt};
  bool require_checksum = true;
  double latency = 0.0;  // s from the heading's measurement to its sentence's first byte
};

struct CompassStats {
  uint64_t sentences = 0;  // complete lines seen
  uint64_t headings = 0;   // published
  uint64_t discarded_bytes = 0;
  diagnostics::EventCounter rejected;
  diagnostics::EventCounter ignored;
};

struct CompassOutput {
  double stamp = 0.0;
  compass::Heading heading;
};

class CompassDevice {
 public:
  CompassDevice(const CompassConfig& config, std::function<void(const CompassOutput&)> on_heading);

  void onBytes(const uint8_t* data, std::size_t size, double receive_time);
  CompassStats stats() const;

 private:
  void onLine(const std::string& line, double stamp);

  CompassConfig config_;
  std::function<void(const CompassOutput&)> on_heading_;
  nmea::LineAssembler assembler_;
  CompassStats stats_;
};

}  // namespace boards
}  // namespace robot_driver
