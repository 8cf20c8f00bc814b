#include "robot_driver/emulation/board_emulators.h"

#include <functional>
#include <mutex>
#include <optional>

#include "robot_driver/emulation/pseudo_terminal.h"
#include "robot_driver/emulation/reading_encoding.h"
#include "robot_driver/protocol/board_messages.h"
#include "robot_driver/protocol/frame.h"
#include "robot_driver/timing/board_clock.h"

namespace robot_driver {
namespace emulation {

namespace p = protocol;

const char* boardName(Board board) {
  switch (board) {
    case Board::kEncoders:
      return "encoders";
    case Board::kCompass:
      return "compass";
    case Board::kSonar:
      return "sonar";
    case Board::kBeacons:
      return "beacons";
  }
  return "?";
}

namespace {

p::BoardId frameBoardId(Board board) {
  switch (board) {
    case Board::kSonar:
      return p::BoardId::kSonar;
    case Board::kBeacons:
      return p::BoardId::kBeacon;
    default:
      return p::BoardId::kMotor;
  }
}

}  // namespace

using Command = std::function<void(BoardCommandListener&)>;

// One emulated device: its pty, the decoder of what the driver sends, its counters.
struct Channel {
  Board board;
  std::unique_ptr<PseudoTerminal> pty;
  std::unique_ptr<p::FrameDecoder> decoder;  // null for the compass (NMEA, nothing to decode)
  uint8_t sequence = 0;
  bool held = false;
  BoardStats stats;
};

struct BoardEmulators::Impl {
  EmulatorOptions options;
  sonar::TurretSteps steps;
  mutable std::mutex mutex;
  BoardCommandListener* listener = nullptr;
  std::array<Channel, 4> channels;
  std::vector<Command> commands;    // decoded during poll(), dispatched after the lock is released
  double latest_stamp = 0.0;        // board time of answers that carry one, without a clock
  std::optional<double> poll_time;  // options.clock() at the start of this poll()

  explicit Impl(EmulatorOptions o) : options(std::move(o)), steps(options.turret_step_deg) {}

  Channel& channel(Board b) { return channels[static_cast<std::size_t>(b)]; }

  void send(Channel& c, uint8_t type, std::vector<uint8_t> payload) {
    c.pty->queue(p::encodeFrame(frameBoardId(c.board), type, c.sequence++, std::move(payload)));
    ++c.stats.messages_sent;
  }

  void ack(Channel& c, const p::Frame& command, p::AckStatus status) {
    if (status == p::AckStatus::kOk) {
      ++c.stats.commands;
    } else {
      ++c.stats.rejected_commands;
    }
    send(c, p::msg::kAck, p::encode(p::Ack{command.type, command.sequence, status}));
  }

  double boardNow() const { return poll_time.value_or(latest_stamp) + options.board_clock_offset; }

  void turretPosition(Channel& c, uint8_t turret, uint16_t step) {
    p::TurretPosition m;
    m.time_us = timing::toBoardMicros(boardNow());
    m.turret = turret;
    m.state = p::TurretState::kIdle;
    m.step = step;
    send(c, p::msg::kTurretPosition, p::encode(m));
  }

  void onFrame(Channel& c, const p::Frame& f) {
    if (f.board != static_cast<uint8_t>(frameBoardId(c.board)) || !p::isHostToBoard(f.type)) {
      ++c.stats.rejected_commands;
      return;
    }
    if (f.type == p::msg::kRequestIdent) {
      ++c.stats.commands;
      const uint32_t time_us = timing::toBoardMicros(boardNow());
      send(c, p::msg::kIdent,
           p::encode(p::Ident{options.firmware_major, options.firmware_minor, time_us}));
      return;
    }
    if (c.board == Board::kEncoders && f.type == p::msg::kSetWheelSpeeds) {
      const auto d = p::decodeWheelSpeeds(f.payload);
      if (!d.ok()) {
        ++c.stats.rejected_commands;  // streamed setpoints are not acknowledged
        return;
      }
      ++c.stats.commands;
      const double left = d.value->left_mm_s * 1e-3, right = d.value->right_mm_s * 1e-3;
      commands.push_back([left, right](BoardCommandListener& l) { l.onWheelSpeeds(left, right); });
      return;
    }
    if (c.board == Board::kSonar) {
      onSonarCommand(c, f);
      return;
    }
    ack(c, f, p::AckStatus::kUnknownCommand);
  }

  void onSonarCommand(Channel& c, const p::Frame& f) {
    switch (f.type) {
      case p::msg::kSetSonarMode: {
        const auto d = p::decodeSonarMode(f.payload);
        if (!d.ok() || d.value->max_range_mm == 0) return ack(c, f, p::AckStatus::kBadParameter);
        const auto pattern = static_cast<SonarPattern>(d.value->pattern);
        const double range = d.value->max_range_mm * 1e-3;
        commands.push_back(
            [pattern, range](BoardCommandListener& l) { l.onSonarMode(pattern, range); });
        return ack(c, f, p::AckStatus::kOk);
      }
      case p::msg::kTurretReset: {
        const auto d = p::decodeTurretReset(f.payload);
        if (!d.ok() || d.value->turret >= options.turrets) {
          return ack(c, f, p::AckStatus::kBadParameter);
        }
        const uint8_t turret = d.value->turret;
        commands.push_back([turret](BoardCommandListener& l) { l.onTurretReset(turret); });
        ack(c, f, p::AckStatus::kOk);
        return turretPosition(c, turret, 0);
      }
      case p::msg::kTurretPoint: {
        const auto d = p::decodeTurretPoint(f.payload);
        if (!d.ok() || d.value->step >= steps.stepsPerRevolution() ||
            d.value->turret >= options.turrets) {
          return ack(c, f, p::AckStatus::kBadParameter);
        }
        const uint8_t turret = d.value->turret;
        const double angle = steps.angleOf(d.value->step);
        commands.push_back(
            [turret, angle](BoardCommandListener& l) { l.onTurretPointTo(turret, angle); });
        ack(c, f, p::AckStatus::kOk);
        return turretPosition(c, turret, d.value->step);
      }
      default:
        return ack(c, f, p::AckStatus::kUnknownCommand);
    }
  }
};

BoardEmulators::BoardEmulators(BoardCommandListener* listener, EmulatorOptions options)
    : impl_(std::make_unique<Impl>(std::move(options))) {
  impl_->listener = listener;
  for (Board b : kAllBoards) {
    Channel& c = impl_->channel(b);
    c.board = b;
    c.pty = std::make_unique<PseudoTerminal>(impl_->options.max_pending_bytes);
    const auto link = impl_->options.links.find(b);
    if (link != impl_->options.links.end() && !link->second.empty()) c.pty->link(link->second);
    if (b != Board::kCompass) {
      Impl* impl = impl_.get();
      c.decoder =
          std::make_unique<p::FrameDecoder>([impl, &c](const p::Frame& f) { impl->onFrame(c, f); },
                                            [&c](p::FrameError) { ++c.stats.rejected_commands; });
    }
  }
}

BoardEmulators::~BoardEmulators() = default;

std::string BoardEmulators::devicePath(Board board) const {
  return impl_->channels[static_cast<std::size_t>(board)].pty->slavePath();
}

void BoardEmulators::setListener(BoardCommandListener* listener) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->listener = listener;
}

void BoardEmulators::onWheels(const WheelReading& reading) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->latest_stamp = std::max(impl_->latest_stamp, reading.stamp);
  impl_->send(impl_->channel(Board::kEncoders), p::msg::kWheelSample,
              p::encode(toWheelSample(reading, impl_->options.board_clock_offset)));
}

void BoardEmulators::onCompass(const CompassReading& reading) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->latest_stamp = std::max(impl_->latest_stamp, reading.stamp);
  Channel& c = impl_->channel(Board::kCompass);
  const std::string sentence = compassSentence(reading, impl_->options);
  c.pty->queue(std::vector<uint8_t>(sentence.begin(), sentence.end()));
  ++c.stats.messages_sent;
}

void BoardEmulators::onSonar(const SonarReading& reading) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->latest_stamp = std::max(impl_->latest_stamp, reading.stamp);
  impl_->send(impl_->channel(Board::kSonar), p::msg::kBeltEcho,
              p::encode(toBeltEcho(reading, impl_->options.board_clock_offset)));
}

void BoardEmulators::onTurret(const TurretReading& reading) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->latest_stamp = std::max(impl_->latest_stamp, reading.stamp);
  impl_->send(impl_->channel(Board::kSonar), p::msg::kTurretEcho,
              p::encode(toTurretEcho(reading, impl_->steps, impl_->options.board_clock_offset)));
}

void BoardEmulators::onBeacon(const BeaconReading& reading) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->latest_stamp = std::max(impl_->latest_stamp, reading.stamp);
  impl_->send(impl_->channel(Board::kBeacons), p::msg::kBeaconRange,
              p::encode(toBeaconRange(reading, impl_->options.board_clock_offset)));
}

void BoardEmulators::poll() {
  std::vector<Command> commands;
  BoardCommandListener* listener = nullptr;
  // Outside the lock: the clock may take a lock of its own that is held while readings come.
  std::optional<double> now;
  if (impl_->options.clock) now = impl_->options.clock();
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->poll_time = now;
    for (Channel& c : impl_->channels) {
      const std::vector<uint8_t> in = c.pty->readAvailable();
      c.stats.bytes_received += in.size();
      if (c.decoder) c.decoder->feed(in);
    }
    commands.swap(impl_->commands);
    listener = impl_->listener;
  }
  // A board acts on a command before it acknowledges it: the listener sees every command
  // before the driver can see its acknowledgement.
  if (listener != nullptr) {
    for (const Command& command : commands) command(*listener);
  }
  std::lock_guard<std::mutex> lock(impl_->mutex);
  for (Channel& c : impl_->channels) {
    if (!c.held) c.pty->flush();
  }
}

void BoardEmulators::announceTime(Board board) {
  if (board == Board::kCompass) return;  // NMEA: no clock to announce
  const std::optional<double> now =
      impl_->options.clock ? std::optional<double>(impl_->options.clock()) : std::nullopt;
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const double t = now.value_or(impl_->latest_stamp) + impl_->options.board_clock_offset;
  impl_->send(impl_->channel(board), p::msg::kIdent,
              p::encode(p::Ident{impl_->options.firmware_major, impl_->options.firmware_minor,
                                 timing::toBoardMicros(t)}));
}

void BoardEmulators::hold(Board board, bool held) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->channel(board).held = held;
}

void BoardEmulators::injectBytes(Board board, const std::vector<uint8_t>& bytes) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->channel(board).pty->queue(bytes);
}

void BoardEmulators::injectBytes(Board board, const std::string& text) {
  injectBytes(board, std::vector<uint8_t>(text.begin(), text.end()));
}

BoardStats BoardEmulators::stats(Board board) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const Channel& c = impl_->channels[static_cast<std::size_t>(board)];
  BoardStats s = c.stats;
  s.bytes_written = c.pty->bytesWritten();
  s.bytes_dropped = c.pty->bytesDropped();
  return s;
}

std::size_t BoardEmulators::unreadBytes(Board board) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->channels[static_cast<std::size_t>(board)].pty->unread();
}

}  // namespace emulation
}  // namespace robot_driver
