#pragma once
// The host's end of one framed board (motor/encoder, sonar or beacon): decodes frames from
// the byte stream, rejects those that are not for this board or not from a board, counts
// lost frames from the sequence numbers, answers identification and acknowledgements, maps
// board time to host time, and builds the command frames. IDENT answers carry the board's
// time when sent; requested regularly, they keep the clock offset estimate exact even for
// boards whose measurements all reach the host late (the beacons' time of flight). Not thread-safe
// except for the AckTracker; the ROS adapter serialises calls per board.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "robot_driver/boards/ack_tracker.h"
#include "robot_driver/diagnostics/event_counter.h"
#include "robot_driver/protocol/board_messages.h"
#include "robot_driver/protocol/frame.h"
#include "robot_driver/timing/board_clock.h"

namespace robot_driver {
namespace boards {

struct BoardLinkConfig {
  bool use_board_time = true;  // false: stamp with the receive time instead
  // The board clock runs on the host's time base (a simulator's emulated boards): stamps are
  // the board times themselves, unwrapped near the receive time, with no estimate.
  bool board_clock_is_host_time = false;
  timing::BoardClockConfig clock;  // the offset estimate, see timing::BoardClock
  double latency = 0.0;            // s subtracted from receive-time stamps (use_board_time false)
  // Host time now, for the send time of IDENT requests (their answers are then round-trip
  // samples); unset: IDENT answers are one-way samples only.
  std::function<double()> host_clock;
};

struct LinkStats {
  uint64_t frames = 0;           // valid frames from the board
  uint64_t lost_frames = 0;      // gaps in the board's sequence numbers
  uint64_t discarded_bytes = 0;  // bytes outside frames
  uint64_t clock_resets = 0;
  uint64_t time_syncs = 0;       // IDENT answers used as round-trip clock samples
  uint64_t late_time_syncs = 0;  // IDENT answers rejected: late, stale or unrequested
  uint64_t early_stamps = 0;     // stamps before host time 0, published as 0
  std::optional<protocol::Ident> ident;
  double clock_offset = 0.0;       // s, host - board
  double last_delay = 0.0;         // s, receive time - measurement time of the last frame
  double clock_error_bound = 0.0;  // s, of the round-trip offset estimate (0: none yet)
  diagnostics::EventCounter rejected;
};

class BoardLink {
 public:
  // Board messages other than IDENT and ACK, with their receive time.
  using FrameHandler = std::function<void(const protocol::Frame&, double receive_time)>;

  BoardLink(protocol::BoardId board, const BoardLinkConfig& config, FrameHandler on_frame);

  void onBytes(const uint8_t* data, std::size_t size, double receive_time);

  // Host time of a measurement the board stamped board_us, in a frame received at `receive`.
  // Never negative (ROS time cannot be): an earlier time is counted and clamped to 0.
  double stamp(uint32_t board_us, double receive);
  // Unwrapped board time (s) of the last stamp() call; restarts when the board resets.
  double boardSeconds() const { return clock_.boardSeconds(); }
  // With board_clock_is_host_time: the latest host time a frame (a measurement or an IDENT
  // answer) showed the board clock at; host time has got at least this far. Else 0. Any
  // thread.
  double newestHostTime() const { return newest_host_time_.load(); }

  // A command frame with the next sequence number. With expect_ack the tracker waits for it.
  std::vector<uint8_t> command(uint8_t type, std::vector<uint8_t> payload, bool expect_ack,
                               uint8_t* sequence = nullptr);
  // An IDENT request; its send time is remembered to make the answer a round-trip sample.
  std::vector<uint8_t> identRequest();

  void reject(const std::string& reason) { stats_.rejected.add(reason); }
  AckTracker& acks() { return acks_; }
  LinkStats stats() const;

 private:
  void onFrame(const protocol::Frame& frame);

  protocol::BoardId board_;
  BoardLinkConfig config_;
  FrameHandler on_frame_;
  protocol::FrameDecoder decoder_;
  timing::BoardClock clock_;
  AckTracker acks_;
  LinkStats stats_;
  std::optional<uint8_t> last_sequence_;
  uint8_t command_sequence_ = 0;
  double receive_time_ = 0.0;
  std::optional<double> ident_sent_;  // host time of the unanswered IDENT request
  std::atomic<double> newest_host_time_{0.0};
  void showed(double host_time);
};

}  // namespace boards
}  // namespace robot_driver
