#pragma once
// Builds board frames for the board handler tests.

#include <vector>

#include "robot_driver/protocol/board_messages.h"
#include "robot_driver/protocol/frame.h"

namespace robot_driver {
namespace boards {
namespace testing {

inline std::vector<uint8_t> frameBytes(protocol::BoardId board, uint8_t type, uint8_t sequence,
                                       std::vector<uint8_t> payload) {
  return protocol::encodeFrame(board, type, sequence, std::move(payload));
}

template <typename Board>
void feed(Board& board, const std::vector<uint8_t>& bytes, double receive_time) {
  board.onBytes(bytes.data(), bytes.size(), receive_time);
}

}  // namespace testing
}  // namespace boards
}  // namespace robot_driver
