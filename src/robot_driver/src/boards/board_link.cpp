#include "robot_driver/boards/board_link.h"

namespace robot_driver {
namespace boards {

namespace p = protocol;

BoardLink::BoardLink(p::BoardId board, const BoardLinkConfig& config, FrameHandler on_frame)
    : board_(board),
      config_(config),
      on_frame_(std::move(on_frame)),
      decoder_([this](const p::Frame& f) { onFrame(f); },
               [this](p::FrameError e) { stats_.rejected.add(p::frameErrorName(e)); }),
      clock_(config.clock) {}

void BoardLink::onBytes(const uint8_t* data, std::size_t size, double receive_time) {
  receive_time_ = receive_time;
  decoder_.feed(data, size);
}

double BoardLink::stamp(uint32_t board_us, double receive) {
  double host = clock_.toHost(board_us, receive);  // also unwraps the board time
  if (config_.board_clock_is_host_time) showed(host = timing::unwrapNear(board_us, receive));
  if (!config_.use_board_time) host = receive - config_.latency;
  if (host >= 0.0) return host;
  ++stats_.early_stamps;
  return 0.0;
}

void BoardLink::showed(double host_time) {
  // A board time far behind the newest (a restarted simulation) starts the record anew.
  const double newest = newest_host_time_.load();
  if (host_time > newest || host_time < newest - config_.clock.max_backstep) {
    newest_host_time_.store(host_time);
  }
}

std::vector<uint8_t> BoardLink::identRequest() {
  if (config_.host_clock) ident_sent_ = config_.host_clock();
  return command(p::msg::kRequestIdent, {}, false);
}

std::vector<uint8_t> BoardLink::command(uint8_t type, std::vector<uint8_t> payload, bool expect_ack,
                                        uint8_t* sequence) {
  const uint8_t seq = command_sequence_++;
  if (sequence != nullptr) *sequence = seq;
  if (expect_ack) acks_.expect(type, seq);
  return p::encodeFrame(board_, type, seq, std::move(payload));
}

LinkStats BoardLink::stats() const {
  LinkStats s = stats_;
  s.discarded_bytes = decoder_.discardedBytes();
  s.clock_resets = clock_.resets();
  s.clock_offset = clock_.offset();
  s.last_delay = clock_.lastDelay();
  s.clock_error_bound = clock_.errorBound();
  return s;
}

void BoardLink::onFrame(const p::Frame& f) {
  if (f.board != static_cast<uint8_t>(board_)) {
    stats_.rejected.add("frame from another board (id " + std::to_string(f.board) + ")");
    return;
  }
  if (p::isHostToBoard(f.type)) {
    stats_.rejected.add("host-to-board frame received (loopback?)");
    return;
  }
  ++stats_.frames;
  if (last_sequence_) {
    stats_.lost_frames += static_cast<uint8_t>(f.sequence - *last_sequence_ - 1);
  }
  last_sequence_ = f.sequence;
  if (f.type == p::msg::kIdent) {
    const auto d = p::decodeIdent(f.payload);
    if (!d.ok()) return reject(std::string("IDENT: ") + p::payloadErrorName(d.error));
    stats_.ident = *d.value;
    if (config_.board_clock_is_host_time) {
      showed(timing::unwrapNear(d.value->time_us, receive_time_));
    }
    if (ident_sent_ && clock_.onRoundTrip(d.value->time_us, *ident_sent_, receive_time_)) {
      ++stats_.time_syncs;
    } else {
      ++stats_.late_time_syncs;
      if (!ident_sent_) clock_.toHost(d.value->time_us, receive_time_);  // still a bound
    }
    ident_sent_.reset();
    return;
  }
  if (f.type == p::msg::kAck) {
    const auto d = p::decodeAck(f.payload);
    if (!d.ok()) return reject(std::string("ACK: ") + p::payloadErrorName(d.error));
    if (!acks_.resolve(*d.value)) reject("unexpected acknowledgement");
    return;
  }
  on_frame_(f, receive_time_);
}

}  // namespace boards
}  // namespace robot_driver
