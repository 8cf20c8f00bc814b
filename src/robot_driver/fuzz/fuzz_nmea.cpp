// The compass's byte stream: line assembly, sentence and heading parsing, conversion to yaw.
#include <cmath>
#include <string>

#include "fuzz_checks.h"
#include "robot_driver/boards/compass_device.h"
#include "robot_driver/nmea/heading_sentence.h"
#include "robot_driver/nmea/sentence.h"

using namespace robot_driver;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  // The whole input as one sentence, strict and lenient.
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (bool strict : {true, false}) {
    const nmea::SentenceResult s = nmea::parseSentence(text, strict);
    if (s.sentence) {
      const nmea::HeadingResult h = nmea::parseHeading(*s.sentence);
      if (h.heading) {
        fuzz::require(h.heading->heading_deg >= 0.0 && h.heading->heading_deg < 360.0,
                      "heading in [0, 360)");
      }
    }
  }
  // And as a stream through the driver's compass device.
  boards::CompassConfig config;
  config.talkers = {};
  config.conversion.variation_deg = -3.5;
  config.conversion.deviation = compass::DeviationTable({{0.0, 2.0}, {90.0, -1.5}, {200.0, 4.0}});
  compass::ConverterConfig conversion = config.conversion;
  boards::CompassDevice device(config, [](const boards::CompassOutput& out) {
    const compass::Heading& h = out.heading;
    for (double deg : {h.sensor_deg, h.magnetic_deg, h.true_deg}) {
      fuzz::require(fuzz::finite(deg) && deg >= 0.0 && deg < 360.0, "headings in [0, 360)");
    }
    fuzz::require(fuzz::finite(h.yaw) && h.yaw > -M_PI && h.yaw <= M_PI, "yaw in (-pi, pi]");
  });
  fuzz::feedInChunks(data, size,
                     [&](const uint8_t* d, std::size_t n, double t) { device.onBytes(d, n, t); });
  const boards::CompassStats stats = device.stats();
  fuzz::require(stats.headings <= stats.sentences, "more headings than sentences");
  (void)conversion;
  return 0;
}
