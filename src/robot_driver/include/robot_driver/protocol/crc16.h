#pragma once
// CRC-16/CCITT-FALSE (polynomial 0x1021, initial value 0xFFFF, no reflection, no final XOR):
// the check value of the ASCII string "123456789" is 0x29B1. It protects every board frame
// (doc/board_protocol.md); cheap enough for the boards' 8-bit microcontrollers.

#include <cstddef>
#include <cstdint>

namespace robot_driver {
namespace protocol {

uint16_t crc16(const uint8_t* data, std::size_t size, uint16_t crc = 0xFFFF);

}  // namespace protocol
}  // namespace robot_driver
