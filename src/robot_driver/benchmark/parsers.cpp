// Throughput of the driver's byte-level code, against the baseline of what the serial lines
// can deliver: a 115200-baud board line carries 11520 bytes/s, the 4800-baud compass 480.
//   rosrun robot_driver robot_driver_bench_parsers
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "robot_driver/boards/compass_device.h"
#include "robot_driver/boards/encoder_board.h"
#include "robot_driver/protocol/board_messages.h"
#include "robot_driver/protocol/frame.h"

namespace p = robot_driver::protocol;
namespace b = robot_driver::boards;

namespace {

std::vector<uint8_t> wheelStream(int samples) {
  std::vector<uint8_t> out;
  for (int i = 0; i < samples; ++i) {
    p::WheelSample w;
    w.time_us = static_cast<uint32_t>(50000u * i);
    w.left_count = w.right_count = static_cast<uint16_t>(159 * i);
    w.left_speed_mm_s = w.right_speed_mm_s = 1000;
    const auto bytes = p::encodeFrame(p::BoardId::kMotor, p::msg::kWheelSample,
                                      static_cast<uint8_t>(i), p::encode(w));
    out.insert(out.end(), bytes.begin(), bytes.end());
  }
  return out;
}

// Baseline: the bytes per second the fastest board line delivers.
void BM_LineRate115200(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(state.iterations());
  state.counters["bytes_per_second"] = 11520;
}
BENCHMARK(BM_LineRate115200)->Iterations(1);

void BM_FrameDecoder(benchmark::State& state) {
  const auto stream = wheelStream(1000);
  uint64_t frames = 0;
  p::FrameDecoder d([&](const p::Frame&) { ++frames; }, [](p::FrameError) {});
  for (auto _ : state) d.feed(stream);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * stream.size()));
  benchmark::DoNotOptimize(frames);
}
BENCHMARK(BM_FrameDecoder);

void BM_EncoderBoardWithOdometry(benchmark::State& state) {
  const auto stream = wheelStream(1000);
  for (auto _ : state) {
    b::EncoderBoardConfig c;
    c.limits.counts_per_metre = 2000 / (2 * M_PI * 0.1);
    uint64_t steps = 0;
    b::EncoderBoard board(c,
                          {[](const b::WheelState&) {}, [&](const b::OdometryStep&) { ++steps; }});
    board.onBytes(stream.data(), stream.size(), 100.0);
    benchmark::DoNotOptimize(steps);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * stream.size()));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * 1000));
}
BENCHMARK(BM_EncoderBoardWithOdometry);

void BM_CompassNmeaStream(benchmark::State& state) {
  std::string text;
  for (int i = 0; i < 1000; ++i) {
    text += "$HCHDG,98.3,0.0,E,12.6,W*57\r\n$GPGGA,1,2,3*4F\r\n";
  }
  b::CompassConfig c;
  c.conversion.deviation = robot_driver::compass::DeviationTable({{0, 1}, {180, -1}});
  uint64_t headings = 0;
  b::CompassDevice device(c, [&](const b::CompassOutput&) { ++headings; });
  for (auto _ : state) {
    device.onBytes(reinterpret_cast<const uint8_t*>(text.data()), text.size(), 1.0);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  benchmark::DoNotOptimize(headings);
}
BENCHMARK(BM_CompassNmeaStream);

}  // namespace

BENCHMARK_MAIN();
