#include "robot_driver/nmea/sentence.h"

#include <gtest/gtest.h>

namespace robot_driver {
namespace nmea {
namespace {

TEST(NmeaChecksum, XorBetweenDollarAndStar) {
  EXPECT_EQ(checksum("HCHDG,98.3,0.0,E,12.6,W"), 0x57);
  EXPECT_EQ(checksum(""), 0);
}

TEST(NmeaFormat, BuildsAValidSentence) {
  EXPECT_EQ(formatSentence("HCHDM", {"45.8", "M"}), "$HCHDM,45.8,M*10\r\n");
  EXPECT_EQ(formatSentence("HCHDG", {"101.1", "", "", "7.1", "W"}), "$HCHDG,101.1,,,7.1,W*3C\r\n");
}

TEST(NmeaParse, SplitsAddressAndFields) {
  const auto r = parseSentence("$HCHDG,101.1,,,7.1,W*3C\r\n");
  ASSERT_TRUE(r.sentence);
  EXPECT_EQ(r.sentence->talker, "HC");
  EXPECT_EQ(r.sentence->formatter, "HDG");
  EXPECT_TRUE(r.sentence->has_checksum);
  EXPECT_EQ(r.sentence->fields, (std::vector<std::string>{"101.1", "", "", "7.1", "W"}));
}

TEST(NmeaParse, LowerCaseChecksumDigitsAreAccepted) {
  EXPECT_TRUE(parseSentence("$HCHDG,101.1,,,7.1,W*3c").sentence);
}

TEST(NmeaParse, ChecksumErrors) {
  EXPECT_EQ(parseSentence("$HCHDG,101.1,,,7.1,W*3D").error, SentenceError::kBadChecksum);
  // A real-world line whose checksum is wrong (quoted as an example in a compass driver).
  EXPECT_EQ(parseSentence("$HCHDM,238.5,M*29").error, SentenceError::kBadChecksum);
  EXPECT_EQ(parseSentence("$HCHDG,101.1,,,7.1,W*3").error, SentenceError::kMalformedChecksum);
  EXPECT_EQ(parseSentence("$HCHDG,101.1,,,7.1,W*3G").error, SentenceError::kMalformedChecksum);
  EXPECT_EQ(parseSentence("$HCHDG,101.1,,,7.1,W*3C0").error, SentenceError::kMalformedChecksum);
  EXPECT_EQ(parseSentence("$HCHDM,238,M").error, SentenceError::kMissingChecksum);
  const auto lenient = parseSentence("$HCHDM,238,M", false);
  ASSERT_TRUE(lenient.sentence);
  EXPECT_FALSE(lenient.sentence->has_checksum);
}

TEST(NmeaParse, StructuralErrors) {
  EXPECT_EQ(parseSentence("HCHDM,238,M*25").error, SentenceError::kMissingStart);
  EXPECT_EQ(parseSentence("").error, SentenceError::kMissingStart);
  EXPECT_EQ(parseSentence("$HCHD,238,M", false).error, SentenceError::kBadAddress);
  EXPECT_EQ(parseSentence("$hchdm,238,M", false).error, SentenceError::kBadAddress);
  EXPECT_EQ(parseSentence("$HCHDM,23$8,M", false).error, SentenceError::kBadCharacter);
  EXPECT_EQ(parseSentence("$HCHDM,23\x01,M", false).error, SentenceError::kBadCharacter);
}

TEST(NmeaParse, ProprietarySentences) {
  const auto r = parseSentence("$PAMTC,EN,HDG", false);
  ASSERT_TRUE(r.sentence);
  EXPECT_TRUE(r.sentence->proprietary);
  EXPECT_EQ(r.sentence->formatter, "AMT");
}

}  // namespace
}  // namespace nmea
}  // namespace robot_driver
