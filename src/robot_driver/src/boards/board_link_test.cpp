#include "robot_driver/boards/board_link.h"

#include <gtest/gtest.h>

#include "board_test_util.h"
#include "robot_driver/timing/board_clock.h"

namespace robot_driver {
namespace boards {
namespace {

namespace p = protocol;
using testing::feed;
using testing::frameBytes;

struct Harness {
  std::vector<double> stamps;
  BoardLink link;
  explicit Harness(const BoardLinkConfig& c)
      : link(p::BoardId::kSonar, c, [this](const p::Frame& f, double receive) {
          const auto d = p::decodeBeltEcho(f.payload);
          stamps.push_back(link.stamp(d.value->time_us, receive));
        }) {}
  void echo(double board_time, double receive) {
    p::BeltEcho b;
    b.time_us = timing::toBoardMicros(board_time);
    feed(link, frameBytes(p::BoardId::kSonar, p::msg::kBeltEcho, sequence++, p::encode(b)),
         receive);
  }
  uint8_t sequence = 0;
};

TEST(BoardLink, ABoardClockOnHostTimeIsTheStampWhateverTheArrival) {
  // A simulator's boards: the host's view of the clock lags or leads the bytes by up to a
  // few clock steps; the stamps are the board times, also across the 32-bit wrap.
  BoardLinkConfig c;
  c.board_clock_is_host_time = true;
  Harness h(c);
  const double wrap = 4294.967296;
  h.echo(10.125, 10.09);  // the host has not seen the newest /clock yet
  h.echo(10.375, 10.5);
  h.echo(wrap + 0.002, wrap - 0.01);
  ASSERT_EQ(h.stamps.size(), 3u);
  EXPECT_NEAR(h.stamps[0], 10.125, 1e-9);
  EXPECT_NEAR(h.stamps[1], 10.375, 1e-9);
  EXPECT_NEAR(h.stamps[2], wrap + 0.002, 1e-9);
  // The estimate alone, fed the same arrivals, is pulled early by the lagging host view.
  Harness estimated({});
  estimated.echo(10.125, 10.09);
  estimated.echo(10.375, 10.5);
  EXPECT_LT(estimated.stamps[1], 10.375 - 0.03);
}

TEST(BoardLink, ABoardClockOnHostTimeShowsHowFarHostTimeHasGot) {
  BoardLinkConfig c;
  c.board_clock_is_host_time = true;
  Harness h(c);
  h.echo(10.125, 10.09);
  EXPECT_NEAR(h.link.newestHostTime(), 10.125, 1e-9);
  h.echo(10.05, 10.2);  // an older measurement reported late does not lower it
  EXPECT_NEAR(h.link.newestHostTime(), 10.125, 1e-9);
  feed(h.link,
       frameBytes(p::BoardId::kSonar, p::msg::kIdent, h.sequence++,
                  p::encode(p::Ident{1, 0, timing::toBoardMicros(10.3)})),
       10.2);  // an IDENT answer (announced time) raises it
  EXPECT_NEAR(h.link.newestHostTime(), 10.3, 1e-9);
  h.echo(2.0, 2.01);  // a new simulation: far behind, a new record
  EXPECT_NEAR(h.link.newestHostTime(), 2.0, 1e-9);
  // The estimate shows nothing.
  Harness estimated({});
  estimated.echo(10.125, 10.09);
  EXPECT_EQ(estimated.link.newestHostTime(), 0.0);
}

TEST(BoardLink, AStampBeforeTimeZeroIsCountedAndClampedNotThrown) {
  BoardLinkConfig c;
  c.board_clock_is_host_time = true;
  Harness h(c);
  h.echo(-0.004, 0.001);  // a board time from before the simulation started
  ASSERT_EQ(h.stamps.size(), 1u);
  EXPECT_EQ(h.stamps[0], 0.0);
  EXPECT_EQ(h.link.stats().early_stamps, 1u);
}

TEST(BoardLink, IdentAnswersToRequestsAreRoundTripSamples) {
  double now = 20.0;
  BoardLinkConfig c;
  c.host_clock = [&] { return now; };
  Harness h(c);
  h.echo(5.0, 15.2);  // board 10 s behind, this frame 0.2 s late: a poor bound
  h.link.identRequest();
  now = 20.004;  // answered (board time 10.002) after 4 ms
  feed(h.link,
       frameBytes(p::BoardId::kSonar, p::msg::kIdent, h.sequence++,
                  p::encode(p::Ident{1, 0, timing::toBoardMicros(10.002)})),
       now);
  // Unrequested answers and late ones are not round trips.
  feed(h.link,
       frameBytes(p::BoardId::kSonar, p::msg::kIdent, h.sequence++,
                  p::encode(p::Ident{1, 0, timing::toBoardMicros(10.5)})),
       20.6);
  h.echo(11.0, 21.3);
  const LinkStats s = h.link.stats();
  EXPECT_EQ(s.time_syncs, 1u);
  EXPECT_EQ(s.late_time_syncs, 1u);
  EXPECT_NEAR(s.clock_error_bound, 0.002 + 1e-4 * 1.296, 1e-9);  // aged by max_drift
  ASSERT_EQ(h.stamps.size(), 2u);
  EXPECT_NEAR(h.stamps[1], 21.0, 1e-5);
}

}  // namespace
}  // namespace boards
}  // namespace robot_driver
