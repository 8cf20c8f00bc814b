#include "robot_driver/nmea/line_assembler.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace robot_driver {
namespace nmea {
namespace {

struct Lines {
  std::vector<std::pair<std::string, double>> lines;
  std::vector<LineError> errors;
  LineAssembler assembler{[this](const std::string& l, double t) { lines.emplace_back(l, t); },
                          [this](LineError e) { errors.push_back(e); }};
  void feed(const std::string& s, double t) {
    assembler.feed(reinterpret_cast<const uint8_t*>(s.data()), s.size(), t);
  }
};

TEST(LineAssembler, SentencesSplitAcrossChunksKeepTheirStartTime) {
  Lines l;
  l.feed("noise$HCHDM,45.8", 1.0);
  l.feed(",M*10\r\n$HCHDM,", 2.0);
  l.feed("172.5,M*28\r\n", 3.0);
  ASSERT_EQ(l.lines.size(), 2u);
  EXPECT_EQ(l.lines[0].first, "$HCHDM,45.8,M*10");
  EXPECT_EQ(l.lines[0].second, 1.0);
  EXPECT_EQ(l.lines[1].first, "$HCHDM,172.5,M*28");
  EXPECT_EQ(l.lines[1].second, 2.0);
  EXPECT_EQ(l.assembler.discardedBytes(), 5u);
  EXPECT_TRUE(l.errors.empty());
}

TEST(LineAssembler, BareLfAndCrTerminate) {
  Lines l;
  l.feed("$A\n$B\r$C\r\n", 0.0);
  ASSERT_EQ(l.lines.size(), 3u);
  EXPECT_EQ(l.lines[2].first, "$C");
}

TEST(LineAssembler, TruncatedSentenceIsReportedAndTheNextOneKept) {
  Lines l;
  l.feed("$HCHDG,98.3,0.0$HCHDM,45.8,M*10\r\n", 0.0);
  EXPECT_EQ(l.errors, std::vector<LineError>{LineError::kTruncated});
  ASSERT_EQ(l.lines.size(), 1u);
  EXPECT_EQ(l.lines[0].first, "$HCHDM,45.8,M*10");
}

TEST(LineAssembler, OverlongAndBinaryLinesAreDroppedUntilTheNextSentence) {
  Lines l;
  l.feed("$" + std::string(100, 'A') + "\r\n", 0.0);
  l.feed(std::string("$HCHDM,4\xB5.8,M*10\r\n"), 0.0);
  l.feed("$HCHDM,45.8,M*10\r\n", 0.0);
  EXPECT_EQ(l.errors, (std::vector<LineError>{LineError::kTooLong, LineError::kNonAscii}));
  ASSERT_EQ(l.lines.size(), 1u);
  // 80 characters (82 with <CR><LF>) is the longest legal sentence.
  l.feed("$" + std::string(79, 'A') + "\r\n", 0.0);
  ASSERT_EQ(l.lines.size(), 2u);
  EXPECT_EQ(l.lines[1].first.size(), 80u);
}

}  // namespace
}  // namespace nmea
}  // namespace robot_driver
