#include "robot_driver/boards/beacon_board.h"

#include <gtest/gtest.h>

#include "board_test_util.h"

namespace robot_driver {
namespace boards {
namespace {

namespace p = protocol;
using testing::feed;
using testing::frameBytes;

TEST(BeaconBoard, RangesAreStampedWithTheirMeasurementTime) {
  std::vector<BeaconRangeOutput> out;
  BeaconBoardConfig c;
  c.receivers = 2;
  c.emitters = 2;
  BeaconBoard board(c, [&](const BeaconRangeOutput& r) { out.push_back(r); });
  // The board clock runs 500 s behind; frames arrive 40 ms (the first) or 5 ms late.
  const auto range = [](uint32_t us, uint8_t rx, uint8_t em, bool valid, uint16_t mm) {
    p::BeaconRange m;
    m.time_us = us;
    m.receiver = rx;
    m.emitter = em;
    m.valid = valid;
    m.range_mm = mm;
    return p::encode(m);
  };
  feed(board, frameBytes(p::BoardId::kBeacon, p::msg::kBeaconRange, 0, range(0, 0, 0, true, 5000)),
       500.040);
  feed(board,
       frameBytes(p::BoardId::kBeacon, p::msg::kBeaconRange, 1, range(1500000, 1, 1, true, 7250)),
       501.505);
  feed(board,
       frameBytes(p::BoardId::kBeacon, p::msg::kBeaconRange, 2, range(3000000, 0, 2, true, 100)),
       503.01);
  feed(board,
       frameBytes(p::BoardId::kBeacon, p::msg::kBeaconRange, 3, range(3000000, 1, 0, false, 0)),
       503.01);
  feed(board,  // a third receiver, which robot.yaml does not have
       frameBytes(p::BoardId::kBeacon, p::msg::kBeaconRange, 4, range(3000000, 2, 0, true, 900)),
       503.01);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(board.stats().rejected.count("BEACON_RANGE: receiver 2 is not in robot.yaml"), 1u);
  EXPECT_NEAR(out[1].stamp, 501.5, 0.0051);
  EXPECT_EQ(out[1].receiver, 1);
  EXPECT_EQ(out[1].emitter, 1);
  EXPECT_DOUBLE_EQ(out[1].range, 7.25);
  EXPECT_EQ(board.stats().rejected.count("BEACON_RANGE: emitter 2 is not in the beacon map"), 1u);
  EXPECT_EQ(board.noSignal().count("receiver 1, emitter 0"), 1u);
}

TEST(BeaconBoard, IdentAnswersSynchroniseTheClockForLateMeasurements) {
  // Every range reaches the host 0.3 s after its measurement (time of flight, processing);
  // only the prompt IDENT answer shows the true offset.
  // The request leaves at 70.0010 and is answered (board time 1 ms) at 70.0011: the offset is
  // 70.00005 s +- 50 us.
  std::vector<BeaconRangeOutput> out;
  BeaconBoardConfig config;
  config.receivers = 1;
  config.link.host_clock = [] { return 70.0010; };
  BeaconBoard board(config, [&](const BeaconRangeOutput& r) { out.push_back(r); });
  board.identRequest();
  feed(board, frameBytes(p::BoardId::kBeacon, p::msg::kIdent, 0, p::encode(p::Ident{1, 2, 1000})),
       70.0011);
  p::BeaconRange m;
  m.time_us = 2000000;  // measured at host time 72.00005
  m.valid = true;
  m.range_mm = 3000;
  feed(board, frameBytes(p::BoardId::kBeacon, p::msg::kBeaconRange, 1, p::encode(m)), 72.3001);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].stamp, 72.00005, 1e-6);
  EXPECT_EQ(board.stats().time_syncs, 1u);
  // Aged by 100 ppm over the 2.299 s since the answer.
  EXPECT_NEAR(board.stats().clock_error_bound, 0.00005 + 1e-4 * 2.299, 1e-9);
  ASSERT_TRUE(board.stats().ident);
  EXPECT_EQ(board.stats().ident->firmware_minor, 2);
}

}  // namespace
}  // namespace boards
}  // namespace robot_driver
