#include "robot_driver/protocol/crc16.h"

namespace robot_driver {
namespace protocol {

uint16_t crc16(const uint8_t* data, std::size_t size, uint16_t crc) {
  // Bitwise: frames are a few dozen bytes, and the boards compute it the same way.
  for (std::size_t i = 0; i < size; ++i) {
    crc = static_cast<uint16_t>(crc ^ (static_cast<uint16_t>(data[i]) << 8));
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x8000u) ? static_cast<uint16_t>((crc << 1) ^ 0x1021u)
                            : static_cast<uint16_t>(crc << 1);
    }
  }
  return crc;
}

}  // namespace protocol
}  // namespace robot_driver
