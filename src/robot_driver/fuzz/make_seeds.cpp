// Writes seed inputs for the fuzz targets: valid streams that pass the CRC and checksum
// barriers, so the fuzzer starts inside the decoders. Usage: make_seeds DIR
// (creates DIR/<target>/seed_N).
#include <sys/stat.h>

#include <cstdio>
#include <string>
#include <vector>

#include "robot_driver/nmea/sentence.h"
#include "robot_driver/protocol/board_messages.h"
#include "robot_driver/protocol/frame.h"

using namespace robot_driver;
namespace p = protocol;

namespace {

std::vector<uint8_t> frame(p::BoardId board, uint8_t type, uint8_t seq, std::vector<uint8_t> pl) {
  return p::encodeFrame(board, type, seq, std::move(pl));
}

void write(const std::string& dir, int n, const std::vector<uint8_t>& stream) {
  const std::string path = dir + "/seed_" + std::to_string(n);
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    const uint8_t chunk = 7;  // first byte: chunk size of the feed
    std::fwrite(&chunk, 1, 1, f);
    std::fwrite(stream.data(), 1, stream.size(), f);
    std::fclose(f);
  }
}

void append(std::vector<uint8_t>& out, const std::vector<uint8_t>& bytes) {
  out.insert(out.end(), bytes.begin(), bytes.end());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seeds DIR\n");
    return 2;
  }
  const std::string root = argv[1];
  for (const char* t :
       {"nmea", "encoder_frames", "sonar_frames", "beacon_frames", "wheel_counter_tracker"}) {
    ::mkdir((root + "/" + t).c_str(), 0755);
  }
  {
    std::vector<uint8_t> s;
    for (const char* line :
         {"$HCHDG,98.3,0.0,E,12.6,W*57\r\n", "$HCHDG,101.1,,,7.1,W*3C\r\n", "$HCHDM,172.5,M*28\r\n",
          "$GPHDT,274.07,T*03\r\n", "$PAMTC,EN,HDG*0B\r\n", "$HCHDG,338.9, , ,0.7,W*3D\r\n"}) {
      append(s, std::vector<uint8_t>(line, line + std::string(line).size()));
    }
    write(root + "/nmea", 0, s);
    const std::string one = nmea::formatSentence("HCHDG", {"359.9", "1.5", "E", "3.0", "W"});
    write(root + "/nmea", 1, std::vector<uint8_t>(one.begin(), one.end()));
  }
  {
    std::vector<uint8_t> s;
    for (uint8_t i = 0; i < 8; ++i) {
      p::WheelSample w;
      w.time_us = 50000u * i;
      w.left_count = static_cast<uint16_t>(65500 + 159 * i);
      w.right_count = static_cast<uint16_t>(100 - 159 * i);
      w.left_speed_mm_s = 1000;
      w.right_speed_mm_s = -1000;
      append(s, frame(p::BoardId::kMotor, p::msg::kWheelSample, i, p::encode(w)));
    }
    append(s, frame(p::BoardId::kMotor, p::msg::kIdent, 8, p::encode(p::Ident{1, 0, 400000})));
    write(root + "/encoder_frames", 0, s);
  }
  {
    std::vector<uint8_t> s;
    p::BeltEcho b;
    b.transducer = 5;
    b.echo = true;
    b.range_mm = 1500;
    append(s, frame(p::BoardId::kSonar, p::msg::kBeltEcho, 0, p::encode(b)));
    p::TurretEcho t;
    t.turret = 1;
    t.step = 60;
    t.echo = {true, false, true};
    t.range_mm = {2000, 0, 2100};
    append(s, frame(p::BoardId::kSonar, p::msg::kTurretEcho, 1, p::encode(t)));
    append(s, frame(p::BoardId::kSonar, p::msg::kTurretPosition, 2,
                    p::encode(p::TurretPosition{0, 0, p::TurretState::kIdle, 33})));
    append(s, frame(p::BoardId::kSonar, p::msg::kAck, 3,
                    p::encode(p::Ack{p::msg::kSetSonarMode, 1, p::AckStatus::kOk})));
    write(root + "/sonar_frames", 0, s);
  }
  {
    std::vector<uint8_t> s;
    append(s, frame(p::BoardId::kBeacon, p::msg::kIdent, 0, p::encode(p::Ident{1, 0, 1000})));
    for (uint8_t i = 0; i < 4; ++i) {
      p::BeaconRange r;
      r.time_us = 1500000u * i;
      r.receiver = i % 2;
      r.emitter = i / 2;
      r.valid = true;
      r.range_mm = static_cast<uint16_t>(5000 + 100 * i);
      append(s, frame(p::BoardId::kBeacon, p::msg::kBeaconRange, static_cast<uint8_t>(i + 1),
                      p::encode(r)));
    }
    write(root + "/beacon_frames", 0, s);
  }
  {
    // Config bytes (fuzz_wheel_counter_tracker.cpp), then 8-byte samples: a wheel turning
    // forward at 0.5 m/s through the counter wrap, read every 50 ms.
    std::vector<uint8_t> s = {27, 45 | 0x80, 2, 0};
    uint16_t count = 65000;
    for (int i = 0; i < 12; ++i) {
      count = static_cast<uint16_t>(count + 80);
      append(s, {uint8_t(count & 0xFF), uint8_t(count >> 8), uint8_t(count & 0xFF),
                 uint8_t(count >> 8), 5, 0, 25, 25});
    }
    const std::string path = root + "/wheel_counter_tracker/seed_0";
    if (FILE* f = std::fopen(path.c_str(), "wb")) {
      std::fwrite(s.data(), 1, s.size(), f);
      std::fclose(f);
    }
  }
  return 0;
}
