#include "robot_driver/boards/compass_device.h"

namespace robot_driver {
namespace boards {

CompassDevice::CompassDevice(const CompassConfig& config,
                             std::function<void(const CompassOutput&)> on_heading)
    : config_(config),
      on_heading_(std::move(on_heading)),
      assembler_([this](const std::string& line, double stamp) { onLine(line, stamp); },
                 [this](nmea::LineError e) { stats_.rejected.add(nmea::lineErrorName(e)); }) {}

void CompassDevice::onBytes(const uint8_t* data, std::size_t size, double receive_time) {
  assembler_.feed(data, size, receive_time);
}

CompassStats CompassDevice::stats() const {
  CompassStats s = stats_;
  s.discarded_bytes = assembler_.discardedBytes();
  return s;
}

void CompassDevice::onLine(const std::string& line, double stamp) {
  ++stats_.sentences;
  const nmea::SentenceResult s = nmea::parseSentence(line, config_.require_checksum);
  if (!s.sentence) return stats_.rejected.add(nmea::sentenceErrorName(s.error));
  const nmea::Sentence& sentence = *s.sentence;
  if (sentence.proprietary) return stats_.ignored.add("proprietary sentence");
  if (!config_.talkers.empty() && config_.talkers.count(sentence.talker) == 0) {
    return stats_.ignored.add("talker " + sentence.talker);
  }
  const auto kind = nmea::headingKindFromFormatter(sentence.formatter);
  if (!kind || config_.sentences.count(*kind) == 0) {
    return stats_.ignored.add("sentence " + sentence.formatter);
  }
  const nmea::HeadingResult h = nmea::parseHeading(sentence);
  if (!h.heading) {
    return stats_.rejected.add(sentence.formatter + ": " + nmea::headingErrorName(h.error));
  }
  CompassOutput out;
  out.stamp = stamp - config_.latency;
  // Under simulated time the clock starts near 0: a latency larger than it has no stamp.
  if (out.stamp < 0.0) return stats_.rejected.add("latency larger than the arrival time");
  out.heading = compass::convert(*h.heading, config_.conversion);
  ++stats_.headings;
  if (on_heading_) on_heading_(out);
}

}  // namespace boards
}  // namespace robot_driver
