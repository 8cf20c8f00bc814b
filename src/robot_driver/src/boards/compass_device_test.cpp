#include "robot_driver/boards/compass_device.h"

#include <gtest/gtest.h>

#include <cmath>

namespace robot_driver {
namespace boards {
namespace {

struct Harness {
  std::vector<CompassOutput> out;
  CompassDevice device;
  explicit Harness(const CompassConfig& c)
      : device(c, [this](const CompassOutput& o) { out.push_back(o); }) {}
  void feed(const std::string& s, double t) {
    device.onBytes(reinterpret_cast<const uint8_t*>(s.data()), s.size(), t);
  }
};

TEST(CompassDevice, PublishesHeadingsAndCountsEverythingElse) {
  CompassConfig c;
  c.conversion.variation_deg = 1.5;
  c.conversion.variation_source = compass::CorrectionSource::kConfiguration;
  Harness h(c);
  // A mixed stream: the compass, a GPS on the same bus, proprietary and corrupted lines.
  h.feed("$HCHDG,98.3,0.0,E,12.6,W*57\r\n", 1.0);
  h.feed("$GPGGA,092750.000,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,*76\r\n", 1.1);
  h.feed("$GPHDT,274.07,T*03\r\n", 1.2);
  h.feed("$PAMTC,EN,HDG*0B\r\n", 1.3);
  h.feed("$HCXDR,A,1.2,D,PTCH*62\r\n", 1.4);
  h.feed("$HCHDM,238.5,M*29\r\n", 1.5);  // real-world line with a wrong checksum
  h.feed("$HCHDM,,M*07\r\n", 1.6);       // compass without a valid heading
  h.feed("$HCHDM,172.", 1.7);            // cut off by the next sentence
  h.feed("$HCHDM,172.5,M*28\r\n", 2.0);

  ASSERT_EQ(h.out.size(), 2u);
  EXPECT_EQ(h.out[0].stamp, 1.0);
  EXPECT_EQ(h.out[0].heading.kind, nmea::HeadingKind::kHdg);
  EXPECT_NEAR(h.out[0].heading.true_deg, 98.3 + 1.5, 1e-12);  // configured variation
  EXPECT_NEAR(h.out[0].heading.yaw, (90.0 - 99.8) * M_PI / 180, 1e-12);
  EXPECT_EQ(h.out[1].stamp, 2.0);
  EXPECT_NEAR(h.out[1].heading.true_deg, 174.0, 1e-12);

  const CompassStats s = h.device.stats();
  EXPECT_EQ(s.ignored.count("talker GP"), 2u);
  EXPECT_EQ(s.ignored.count("proprietary sentence"), 1u);
  EXPECT_EQ(s.ignored.count("sentence XDR"), 1u);
  EXPECT_EQ(s.rejected.count("bad checksum"), 1u);
  EXPECT_EQ(s.rejected.count("HDM: empty heading"), 1u);
  EXPECT_EQ(s.rejected.count("truncated sentence"), 1u);
  EXPECT_EQ(s.rejected.total(), 3u);
  EXPECT_EQ(s.headings, 2u);
}

TEST(CompassDevice, LatencyLargerThanTheClockIsACountedRejection) {
  CompassConfig c;
  c.latency = 0.25;
  Harness h(c);
  // Simulated time has just started: the '$' arrives at 0.1 s, before the latency elapsed.
  h.feed("$HCHDM,172.5,M*28\r\n", 0.1);
  h.feed("$HCHDM,172.5,M*28\r\n", 1.1);
  ASSERT_EQ(h.out.size(), 1u);
  EXPECT_NEAR(h.out[0].stamp, 0.85, 1e-12);  // the '$' arrival minus the latency
  EXPECT_EQ(h.device.stats().rejected.count("latency larger than the arrival time"), 1u);
}

TEST(CompassDevice, AcceptedTalkersAndSentencesAreConfigurable) {
  CompassConfig c;
  c.talkers = {};  // any talker
  c.sentences = {nmea::HeadingKind::kHdt};
  Harness h(c);
  h.feed("$HCHDG,98.3,0.0,E,12.6,W*57\r\n$GPHDT,274.07,T*03\r\n", 5.0);
  ASSERT_EQ(h.out.size(), 1u);
  EXPECT_DOUBLE_EQ(h.out[0].heading.true_deg, 274.07);
  EXPECT_EQ(h.device.stats().ignored.count("sentence HDG"), 1u);
}

TEST(CompassDevice, MissingChecksumsCanBeTolerated) {
  CompassConfig c;
  Harness strict(c);
  strict.feed("$HCHDM,238,M\r\n", 0.0);
  EXPECT_TRUE(strict.out.empty());
  EXPECT_EQ(strict.device.stats().rejected.count("missing checksum"), 1u);
  c.require_checksum = false;
  Harness lenient(c);
  lenient.feed("$HCHDM,238,M\r\n", 0.0);
  ASSERT_EQ(lenient.out.size(), 1u);
  EXPECT_DOUBLE_EQ(lenient.out[0].heading.sensor_deg, 238.0);
}

}  // namespace
}  // namespace boards
}  // namespace robot_driver
