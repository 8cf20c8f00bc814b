#include "robot_driver/emulation/board_emulators.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "robot_driver/nmea/heading_sentence.h"
#include "robot_driver/nmea/sentence.h"
#include "robot_driver/protocol/board_messages.h"
#include "robot_driver/protocol/frame.h"

namespace robot_driver {
namespace emulation {
namespace {

namespace p = protocol;

// The driver's end of a pty, opened the plain way (the emulator set it to raw mode).
class DriverEnd {
 public:
  explicit DriverEnd(const std::string& path) : fd_(::open(path.c_str(), O_RDWR | O_NOCTTY)) {}
  ~DriverEnd() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool ok() const { return fd_ >= 0; }
  void write(const std::vector<uint8_t>& bytes) {
    ASSERT_EQ(::write(fd_, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  }
  // Reads until `count` bytes arrived or the timeout passed, polling the emulators meanwhile.
  std::vector<uint8_t> read(std::size_t count, BoardEmulators& emulators, int timeout_ms = 2000) {
    std::vector<uint8_t> out;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (out.size() < count && std::chrono::steady_clock::now() < deadline) {
      emulators.poll();
      pollfd pfd{fd_, POLLIN, 0};
      if (::poll(&pfd, 1, 10) > 0) {
        uint8_t buf[256];
        const ssize_t n = ::read(fd_, buf, sizeof(buf));
        if (n > 0) out.insert(out.end(), buf, buf + n);
      }
    }
    return out;
  }

 private:
  int fd_;
};

struct Recorder : BoardCommandListener {
  std::vector<std::pair<double, double>> speeds;
  std::vector<std::pair<SonarPattern, double>> modes;
  std::vector<uint8_t> resets;
  std::vector<std::pair<uint8_t, double>> points;
  void onWheelSpeeds(double l, double r) override { speeds.emplace_back(l, r); }
  void onSonarMode(SonarPattern p, double range) override { modes.emplace_back(p, range); }
  void onTurretReset(uint8_t t) override { resets.push_back(t); }
  void onTurretPointTo(uint8_t t, double a) override { points.emplace_back(t, a); }
};

std::vector<p::Frame> decodeAll(const std::vector<uint8_t>& bytes, int* errors = nullptr) {
  std::vector<p::Frame> frames;
  p::FrameDecoder d([&](const p::Frame& f) { frames.push_back(f); },
                    [&](p::FrameError) {
                      if (errors) ++*errors;
                    });
  d.feed(bytes);
  return frames;
}

void pollUntil(BoardEmulators& e, const std::function<bool()>& done) {
  for (int i = 0; i < 200 && !done(); ++i) {
    e.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

TEST(BoardEmulators, EveryBoardHasItsOwnPty) {
  BoardEmulators e;
  for (Board a : kAllBoards) {
    EXPECT_EQ(e.devicePath(a).rfind("/dev/pts/", 0), 0u) << e.devicePath(a);
    for (Board b : kAllBoards) {
      if (a != b) {
        EXPECT_NE(e.devicePath(a), e.devicePath(b));
      }
    }
  }
}

TEST(BoardEmulators, WheelReadingBecomesOneFrameOnTheEncoderPty) {
  BoardEmulators e;
  DriverEnd driver(e.devicePath(Board::kEncoders));
  ASSERT_TRUE(driver.ok());
  WheelReading r;
  r.stamp = 12.5;
  r.left_count = 65535;
  r.right_count = 3;
  r.left_speed = 0.25;
  r.right_speed = -0.125;
  e.onWheels(r);
  const auto frames = decodeAll(driver.read(9 + 12, e));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].board, static_cast<uint8_t>(p::BoardId::kMotor));
  EXPECT_EQ(frames[0].type, p::msg::kWheelSample);
  const auto s = p::decodeWheelSample(frames[0].payload);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.value->time_us, 12500000u);
  EXPECT_EQ(s.value->left_count, 65535);
  EXPECT_EQ(s.value->right_count, 3);
  EXPECT_EQ(s.value->left_speed_mm_s, 250);
  EXPECT_EQ(s.value->right_speed_mm_s, -125);
  EXPECT_EQ(e.stats(Board::kEncoders).messages_sent, 1u);
}

TEST(BoardEmulators, AnnouncesTheTimeAndHoldsABoardsOutput) {
  EmulatorOptions o;
  o.clock = [] { return 7.25; };
  BoardEmulators e(nullptr, o);
  DriverEnd encoders(e.devicePath(Board::kEncoders));
  DriverEnd compass(e.devicePath(Board::kCompass));
  ASSERT_TRUE(encoders.ok() && compass.ok());
  e.hold(Board::kCompass, true);
  e.onCompass(CompassReading{7.25, 45.04});
  e.announceTime(Board::kEncoders);
  const auto frames = decodeAll(encoders.read(9 + 6, e));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].type, p::msg::kIdent);
  const auto ident = p::decodeIdent(frames[0].payload);
  ASSERT_TRUE(ident.ok());
  EXPECT_EQ(ident.value->time_us, 7250000u);
  EXPECT_TRUE(compass.read(1, e, 50).empty());  // held
  e.hold(Board::kCompass, false);
  EXPECT_EQ(compass.read(20, e).size(), 20u);
}

TEST(BoardEmulators, CompassSpeaksNmea) {
  EmulatorOptions o;
  o.compass_sentence = CompassSentence::kHdg;
  BoardEmulators e(nullptr, o);
  DriverEnd driver(e.devicePath(Board::kCompass));
  ASSERT_TRUE(driver.ok());
  e.onCompass(CompassReading{1.0, 359.96});
  e.onCompass(CompassReading{2.0, 45.04});
  const std::string expected = "$HCHDG,0.0,,,,*42\r\n$HCHDG,45.0,,,,*73\r\n";
  const auto bytes = driver.read(expected.size(), e);
  const std::string text(bytes.begin(), bytes.end());
  EXPECT_EQ(text, expected);
  const auto parsed = nmea::parseSentence(text.substr(0, text.find('\n') + 1));
  ASSERT_TRUE(parsed.sentence);
  EXPECT_EQ(parsed.sentence->formatter, "HDG");
}

TEST(BoardEmulators, UnreadBytesCountWhatTheDriverHasNotReadYet) {
  BoardEmulators e;
  DriverEnd driver(e.devicePath(Board::kCompass));
  ASSERT_TRUE(driver.ok());
  e.onCompass(CompassReading{1.0, 45.04});
  const std::size_t sentence = std::string("$HCHDG,45.0,,,,*73\r\n").size();
  EXPECT_EQ(e.unreadBytes(Board::kCompass), sentence);  // queued
  e.poll();
  // In the pty, once the kernel has moved it to the line discipline (asynchronously).
  for (int i = 0; i < 1000 && e.unreadBytes(Board::kCompass) != sentence; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(e.unreadBytes(Board::kCompass), sentence);
  EXPECT_EQ(driver.read(sentence, e).size(), sentence);
  EXPECT_EQ(e.unreadBytes(Board::kCompass), 0u);
  EXPECT_EQ(e.unreadBytes(Board::kSonar), 0u);
}

TEST(BoardEmulators, SonarCommandsReachTheListenerAndAreAcknowledged) {
  Recorder rec;
  EmulatorOptions o;
  o.turrets = 2;  // the thesis robot's
  BoardEmulators e(&rec, o);
  DriverEnd driver(e.devicePath(Board::kSonar));
  ASSERT_TRUE(driver.ok());
  p::Frame mode;
  mode.board = static_cast<uint8_t>(p::BoardId::kSonar);
  mode.type = p::msg::kSetSonarMode;
  mode.sequence = 7;
  mode.payload = p::encode(p::SonarMode{p::BeltPattern::kAlternating, 2500});
  p::Frame point = mode;
  point.type = p::msg::kTurretPoint;
  point.sequence = 8;
  point.payload = p::encode(p::TurretPoint{1, 30});
  p::Frame bad_point = point;
  bad_point.sequence = 9;
  bad_point.payload = p::encode(p::TurretPoint{0, 120});  // one revolution: out of range
  p::Frame bad_reset = point;
  bad_reset.type = p::msg::kTurretReset;
  bad_reset.sequence = 10;
  bad_reset.payload = p::encode(p::TurretReset{2});  // a third turret the robot lacks
  for (const auto& f : {mode, point, bad_point, bad_reset}) driver.write(p::encodeFrame(f));

  const auto frames = decodeAll(driver.read(4 * (9 + 3) + (9 + 8), e));
  pollUntil(e, [&] { return !rec.points.empty(); });
  ASSERT_EQ(rec.modes.size(), 1u);
  EXPECT_EQ(rec.modes[0].first, SonarPattern::kAlternating);
  EXPECT_DOUBLE_EQ(rec.modes[0].second, 2.5);
  ASSERT_EQ(rec.points.size(), 1u);
  EXPECT_EQ(rec.points[0].first, 1);
  EXPECT_NEAR(rec.points[0].second, 30 * 3.0 * M_PI / 180.0, 1e-12);

  std::vector<p::Ack> acks;
  int positions = 0;
  for (const auto& f : frames) {
    if (f.type == p::msg::kAck) acks.push_back(*p::decodeAck(f.payload).value);
    if (f.type == p::msg::kTurretPosition) ++positions;
  }
  ASSERT_EQ(acks.size(), 4u);
  EXPECT_EQ(acks[0].command_sequence, 7);
  EXPECT_EQ(acks[0].status, p::AckStatus::kOk);
  EXPECT_EQ(acks[1].command_sequence, 8);
  EXPECT_EQ(acks[2].status, p::AckStatus::kBadParameter);
  EXPECT_EQ(acks[3].command_sequence, 10);
  EXPECT_EQ(acks[3].status, p::AckStatus::kBadParameter);
  EXPECT_TRUE(rec.resets.empty());
  EXPECT_EQ(positions, 1);
  EXPECT_EQ(e.stats(Board::kSonar).rejected_commands, 2u);
}

TEST(BoardEmulators, WheelSpeedCommandsAndCorruptCommands) {
  Recorder rec;
  BoardEmulators e(&rec);
  DriverEnd driver(e.devicePath(Board::kEncoders));
  ASSERT_TRUE(driver.ok());
  const auto command = p::encodeFrame(p::BoardId::kMotor, p::msg::kSetWheelSpeeds, 0,
                                      p::encode(p::WheelSpeeds{-300, 450}));
  auto corrupt = command;
  corrupt[8] ^= 1;
  driver.write(corrupt);
  driver.write(command);
  pollUntil(e, [&] { return !rec.speeds.empty(); });
  ASSERT_EQ(rec.speeds.size(), 1u);
  EXPECT_DOUBLE_EQ(rec.speeds[0].first, -0.3);
  EXPECT_DOUBLE_EQ(rec.speeds[0].second, 0.45);
  EXPECT_EQ(e.stats(Board::kEncoders).rejected_commands, 1u);
}

TEST(BoardEmulators, LinksPointToThePtysAndAreRemoved) {
  const std::string link = "/tmp/robot_driver_emulation_test_link_" + std::to_string(::getpid());
  {
    EmulatorOptions o;
    o.links[Board::kBeacons] = link;
    BoardEmulators e(nullptr, o);
    char target[256] = {};
    ASSERT_GT(::readlink(link.c_str(), target, sizeof(target) - 1), 0);
    EXPECT_EQ(std::string(target), e.devicePath(Board::kBeacons));
    DriverEnd driver(link);
    ASSERT_TRUE(driver.ok());
    BeaconReading b;
    b.stamp = 3.0;
    b.receiver = 1;
    b.emitter = 0;
    b.range = 4.321;
    b.valid = true;
    e.onBeacon(b);
    const auto frames = decodeAll(driver.read(9 + 9, e));
    ASSERT_EQ(frames.size(), 1u);
    const auto d = p::decodeBeaconRange(frames[0].payload);
    ASSERT_TRUE(d.ok());
    EXPECT_EQ(d.value->range_mm, 4321);
    EXPECT_EQ(d.value->receiver, 1);
  }
  EXPECT_NE(::access(link.c_str(), F_OK), 0);
}

TEST(BoardEmulators, UnreadOutputIsBoundedAndCounted) {
  EmulatorOptions o;
  o.max_pending_bytes = 1000;
  BoardEmulators e(nullptr, o);
  // Nobody reads the sonar pty: the kernel buffer fills, then the emulator's queue.
  for (int i = 0; i < 5000; ++i) {
    e.onSonar(SonarReading{i * 0.01, static_cast<uint8_t>(i % 12), 1.0, true});
    if (i % 100 == 0) e.poll();
  }
  e.poll();
  const BoardStats s = e.stats(Board::kSonar);
  EXPECT_EQ(s.messages_sent, 5000u);
  EXPECT_GT(s.bytes_dropped, 0u);
  EXPECT_EQ(s.bytes_written + s.bytes_dropped + 1000 >= 5000u * 17, true);
}

}  // namespace
}  // namespace emulation
}  // namespace robot_driver
