#include "robot_driver/nmea/heading_sentence.h"

#include <gtest/gtest.h>

namespace robot_driver {
namespace nmea {
namespace {

HeadingResult parse(const char* line) {
  const SentenceResult s = parseSentence(line);
  EXPECT_TRUE(s.sentence) << line << ": " << sentenceErrorName(s.error);
  if (!s.sentence) return {};
  return parseHeading(*s.sentence);
}

// Heading sentences as published by real instruments and in the NMEA references.
TEST(HeadingSentence, RealWorldHdgWithDeviationAndVariation) {
  const auto r = parse("$HCHDG,98.3,0.0,E,12.6,W*57");
  ASSERT_TRUE(r.heading);
  EXPECT_EQ(r.heading->kind, HeadingKind::kHdg);
  EXPECT_DOUBLE_EQ(r.heading->heading_deg, 98.3);
  EXPECT_DOUBLE_EQ(*r.heading->deviation_deg, 0.0);
  EXPECT_DOUBLE_EQ(*r.heading->variation_deg, -12.6);
}

TEST(HeadingSentence, RealWorldHdgWithoutDeviation) {
  const auto r = parse("$HCHDG,101.1,,,7.1,W*3C");
  ASSERT_TRUE(r.heading);
  EXPECT_DOUBLE_EQ(r.heading->heading_deg, 101.1);
  EXPECT_FALSE(r.heading->deviation_deg);
  EXPECT_DOUBLE_EQ(*r.heading->variation_deg, -7.1);

  const auto east = parse("$HCHDG,45.8,,,0.6,E*16");
  ASSERT_TRUE(east.heading);
  EXPECT_DOUBLE_EQ(*east.heading->variation_deg, 0.6);
}

TEST(HeadingSentence, RealWorldHdgNearNorthAndSpacePaddedFields) {
  const auto r = parse("$HCHDG,359.6,0.0,E,2.2,W*59");
  ASSERT_TRUE(r.heading);
  EXPECT_DOUBLE_EQ(r.heading->heading_deg, 359.6);
  // A marine compass that pads its empty deviation fields with spaces.
  const auto padded = parse("$HCHDG,338.9, , ,0.7,W*3D");
  ASSERT_TRUE(padded.heading);
  EXPECT_DOUBLE_EQ(padded.heading->heading_deg, 338.9);
  EXPECT_FALSE(padded.heading->deviation_deg);
  EXPECT_DOUBLE_EQ(*padded.heading->variation_deg, -0.7);
}

TEST(HeadingSentence, RealWorldHdmAndHdt) {
  const auto hdm = parse("$HCHDM,172.5,M*28");
  ASSERT_TRUE(hdm.heading);
  EXPECT_EQ(hdm.heading->kind, HeadingKind::kHdm);
  EXPECT_DOUBLE_EQ(hdm.heading->heading_deg, 172.5);
  EXPECT_FALSE(hdm.heading->variation_deg);
  const auto gyro = parse("$GPHDT,274.07,T*03");
  ASSERT_TRUE(gyro.heading);
  EXPECT_EQ(gyro.heading->kind, HeadingKind::kHdt);
  EXPECT_DOUBLE_EQ(gyro.heading->heading_deg, 274.07);
  const auto integrated = parse("$IIHDT,91.8,T*12");
  ASSERT_TRUE(integrated.heading);
  EXPECT_DOUBLE_EQ(integrated.heading->heading_deg, 91.8);
  const auto three_decimals = parse("$GPHDT,123.456,T*32");
  ASSERT_TRUE(three_decimals.heading);
  EXPECT_DOUBLE_EQ(three_decimals.heading->heading_deg, 123.456);
}

TEST(HeadingSentence, HeadingOf360IsNorth) {
  const auto s = parseSentence("$HCHDM,360.0,M", false);
  ASSERT_TRUE(s.sentence);
  const auto r = parseHeading(*s.sentence);
  ASSERT_TRUE(r.heading);
  EXPECT_EQ(r.heading->heading_deg, 0.0);
}

HeadingError errorOf(const char* body) {
  const auto s = parseSentence(body, false);
  EXPECT_TRUE(s.sentence) << body;
  return s.sentence ? parseHeading(*s.sentence).error : HeadingError::kNotHeading;
}

TEST(HeadingSentence, RejectsMalformedFields) {
  EXPECT_EQ(errorOf("$HCHDM,,M"), HeadingError::kEmptyHeading);
  EXPECT_EQ(errorOf("$HCHDM,12a,M"), HeadingError::kBadNumber);
  EXPECT_EQ(errorOf("$HCHDM,1e2,M"), HeadingError::kBadNumber);
  EXPECT_EQ(errorOf("$HCHDM,nan,M"), HeadingError::kBadNumber);
  EXPECT_EQ(errorOf("$HCHDM,+12,M"), HeadingError::kBadNumber);
  EXPECT_EQ(errorOf("$HCHDM,.,M"), HeadingError::kBadNumber);
  EXPECT_EQ(errorOf("$HCHDM,1.2.3,M"), HeadingError::kBadNumber);
  EXPECT_EQ(errorOf("$HCHDM,360.1,M"), HeadingError::kOutOfRange);
  EXPECT_EQ(errorOf("$HCHDM,-0.5,M"), HeadingError::kOutOfRange);
  EXPECT_EQ(errorOf("$HCHDM,12.0,T"), HeadingError::kBadReference);
  EXPECT_EQ(errorOf("$HCHDM"), HeadingError::kMissingFields);
  EXPECT_EQ(errorOf("$HCHDG,12.0,,"), HeadingError::kMissingFields);
  EXPECT_EQ(errorOf("$HCHDG,12.0,1.0,,,"), HeadingError::kBadDirection);
  EXPECT_EQ(errorOf("$HCHDG,12.0,1.0,N,,"), HeadingError::kBadDirection);
  EXPECT_EQ(errorOf("$HCHDG,12.0,,,200.0,E"), HeadingError::kOutOfRange);
  EXPECT_EQ(errorOf("$HCHDG,12.0,,,-2.0,E"), HeadingError::kOutOfRange);
  EXPECT_EQ(errorOf("$GPGGA,1,2,3"), HeadingError::kNotHeading);
  EXPECT_EQ(errorOf("$PAMTC,EN,HDG"), HeadingError::kNotHeading);
}

TEST(HeadingSentence, ExtraTrailingFieldsAreIgnored) {
  const auto s = parseSentence("$HCHDM,12.5,M,extra", false);
  ASSERT_TRUE(s.sentence);
  const auto r = parseHeading(*s.sentence);
  ASSERT_TRUE(r.heading);
  EXPECT_DOUBLE_EQ(r.heading->heading_deg, 12.5);
}

TEST(ParseDecimal, AcceptsNmeaNumbersOnly) {
  EXPECT_EQ(*parseDecimal("0"), 0.0);
  EXPECT_EQ(*parseDecimal("12."), 12.0);
  EXPECT_EQ(*parseDecimal(".5"), 0.5);
  EXPECT_EQ(*parseDecimal("-3.25"), -3.25);
  for (const char* bad : {"", "-", ".", " 1", "1 ", "0x10", "inf", "1e3", "--1", "1,0"}) {
    EXPECT_FALSE(parseDecimal(bad)) << bad;
  }
}

}  // namespace
}  // namespace nmea
}  // namespace robot_driver
