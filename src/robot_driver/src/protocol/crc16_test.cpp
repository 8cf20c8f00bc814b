#include "robot_driver/protocol/crc16.h"

#include <gtest/gtest.h>

#include <cstring>

namespace robot_driver {
namespace protocol {
namespace {

TEST(Crc16, CcittFalseCheckValue) {
  const char* check = "123456789";
  EXPECT_EQ(crc16(reinterpret_cast<const uint8_t*>(check), std::strlen(check)), 0x29B1);
}

TEST(Crc16, EmptyInputIsInitialValue) { EXPECT_EQ(crc16(nullptr, 0), 0xFFFF); }

TEST(Crc16, IncrementalEqualsOneShot) {
  const uint8_t data[] = {0x01, 0x02, 0x81, 0x07, 0x04, 0x10, 0x00, 0xF0, 0xFF};
  const uint16_t partial = crc16(data, 4);
  EXPECT_EQ(crc16(data + 4, sizeof(data) - 4, partial), crc16(data, sizeof(data)));
}

TEST(Crc16, DetectsEverySingleBitFlip) {
  uint8_t data[12] = {0x01, 0x01, 0x01, 0x05, 0x0C, 1, 2, 3, 4, 5, 6, 7};
  const uint16_t good = crc16(data, sizeof(data));
  for (std::size_t byte = 0; byte < sizeof(data); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      data[byte] ^= static_cast<uint8_t>(1u << bit);
      EXPECT_NE(crc16(data, sizeof(data)), good) << "byte " << byte << " bit " << bit;
      data[byte] ^= static_cast<uint8_t>(1u << bit);
    }
  }
}

}  // namespace
}  // namespace protocol
}  // namespace robot_driver
