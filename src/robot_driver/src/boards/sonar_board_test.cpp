#include "robot_driver/boards/sonar_board.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "board_test_util.h"

namespace robot_driver {
namespace boards {
namespace {

namespace p = protocol;
using testing::feed;
using testing::frameBytes;

struct Recorder {
  std::vector<BeltEcho> belt;
  std::vector<TurretEcho> turret;
  std::vector<TurretPosition> positions;
  SonarBoard::Outputs outputs() {
    return {[this](const BeltEcho& e) { belt.push_back(e); },
            [this](const TurretEcho& e) { turret.push_back(e); },
            [this](const TurretPosition& e) { positions.push_back(e); }};
  }
};

// The thesis robot: 12 transducers, two turrets of three receivers.
SonarBoardConfig thesisRobot() {
  SonarBoardConfig c;
  c.belt_transducers = 12;
  c.turret_receivers = {3, 3};
  return c;
}

TEST(SonarBoard, BeltAndTurretEchoes) {
  Recorder rec;
  SonarBoard board(thesisRobot(), rec.outputs());
  p::BeltEcho b;
  b.time_us = 1000000;
  b.transducer = 4;
  b.echo = true;
  b.range_mm = 1234;
  feed(board, frameBytes(p::BoardId::kSonar, p::msg::kBeltEcho, 0, p::encode(b)), 1.01);
  p::TurretEcho t;
  t.time_us = 1100000;
  t.turret = 1;
  t.step = 30;
  t.echo = {true, true, false};
  t.range_mm = {2000, 2010, 0};
  feed(board, frameBytes(p::BoardId::kSonar, p::msg::kTurretEcho, 1, p::encode(t)), 1.11);
  t.step = 120;  // one full revolution: not a position of a 3-degree stepper
  feed(board, frameBytes(p::BoardId::kSonar, p::msg::kTurretEcho, 2, p::encode(t)), 1.2);

  ASSERT_EQ(rec.belt.size(), 1u);
  EXPECT_EQ(rec.belt[0].transducer, 4);
  EXPECT_DOUBLE_EQ(rec.belt[0].range, 1.234);
  EXPECT_NEAR(rec.belt[0].stamp, 1.01, 1e-9);
  ASSERT_EQ(rec.turret.size(), 1u);
  EXPECT_NEAR(rec.turret[0].angle, M_PI / 2, 1e-12);
  EXPECT_EQ(rec.turret[0].echo, (std::vector<bool>{true, true, false}));
  EXPECT_NEAR(rec.turret[0].stamp, 1.11, 1e-9);
  EXPECT_EQ(board.stats().rejected.count("TURRET_ECHO: step beyond one revolution"), 1u);
}

TEST(SonarBoard, IndicesAndReceiverCountsComeFromTheDescription) {
  // A ring of 8 transducers and one turret of two receivers.
  SonarBoardConfig c;
  c.belt_transducers = 8;
  c.turret_receivers = {2};
  Recorder rec;
  SonarBoard board(c, rec.outputs());
  uint8_t seq = 0;
  const auto send = [&](uint8_t type, const std::vector<uint8_t>& payload) {
    feed(board, frameBytes(p::BoardId::kSonar, type, seq++, payload), 1.0);
  };
  p::BeltEcho b;
  b.transducer = 7;
  send(p::msg::kBeltEcho, p::encode(b));
  b.transducer = 8;  // beyond the ring
  send(p::msg::kBeltEcho, p::encode(b));
  p::TurretEcho t;
  t.echo = {true, false};
  t.range_mm = {1500, 0};
  send(p::msg::kTurretEcho, p::encode(t));
  t.turret = 1;  // a turret the robot lacks
  send(p::msg::kTurretEcho, p::encode(t));
  t.turret = 0;
  t.echo = {true, true, true};  // three receivers on a two-receiver turret
  t.range_mm = {1, 2, 3};
  send(p::msg::kTurretEcho, p::encode(t));
  p::TurretPosition pos;
  pos.turret = 1;
  send(p::msg::kTurretPosition, p::encode(pos));

  ASSERT_EQ(rec.belt.size(), 1u);
  EXPECT_EQ(rec.belt[0].transducer, 7);
  ASSERT_EQ(rec.turret.size(), 1u);
  EXPECT_EQ(rec.turret[0].range, (std::vector<double>{1.5, 0.0}));
  EXPECT_TRUE(rec.positions.empty());
  const auto& rejected = board.stats().rejected;
  EXPECT_EQ(rejected.count("BELT_ECHO: transducer 8 is not in robot.yaml"), 1u);
  EXPECT_EQ(rejected.count("TURRET_ECHO: turret 1 is not in robot.yaml"), 1u);
  EXPECT_EQ(rejected.count("TURRET_ECHO: 3 receivers, robot.yaml has 2"), 1u);
  EXPECT_EQ(rejected.count("TURRET_POSITION: turret 1 is not in robot.yaml"), 1u);
}

TEST(SonarBoard, CommandsWaitForTheBoardsAcknowledgement) {
  SonarBoard board({}, {});
  uint8_t seq = 0;
  double rounded = 0.0;
  const auto bytes = board.turretPointCommand(0, 100.0 * M_PI / 180, &rounded, &seq);
  EXPECT_NEAR(rounded, 99.0 * M_PI / 180, 1e-12);
  p::Frame sent;
  p::FrameDecoder d([&](const p::Frame& f) { sent = f; }, [](p::FrameError) {});
  d.feed(bytes);
  EXPECT_EQ(sent.type, p::msg::kTurretPoint);
  EXPECT_EQ(p::decodeTurretPoint(sent.payload).value->step, 33);

  // The board answers from another thread (the transport's) while the caller waits.
  std::thread board_side([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    feed(board,
         frameBytes(p::BoardId::kSonar, p::msg::kAck, 0,
                    p::encode(p::Ack{p::msg::kTurretPoint, seq, p::AckStatus::kOk})),
         2.0);
  });
  const auto status = board.acks().wait(p::msg::kTurretPoint, seq, std::chrono::seconds(2));
  board_side.join();
  ASSERT_TRUE(status);
  EXPECT_EQ(*status, p::AckStatus::kOk);

  // No answer: timeout; a late answer is then counted as unexpected.
  uint8_t seq2 = 0;
  board.modeCommand(p::BeltPattern::kFrontOnly, 2.0, &seq2);
  EXPECT_FALSE(board.acks().wait(p::msg::kSetSonarMode, seq2, std::chrono::milliseconds(10)));
  feed(board,
       frameBytes(p::BoardId::kSonar, p::msg::kAck, 1,
                  p::encode(p::Ack{p::msg::kSetSonarMode, seq2, p::AckStatus::kOk})),
       3.0);
  EXPECT_EQ(board.stats().rejected.count("unexpected acknowledgement"), 1u);
}

}  // namespace
}  // namespace boards
}  // namespace robot_driver
