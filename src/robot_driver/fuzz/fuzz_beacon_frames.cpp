// The beacon board's byte stream: frame decoder, beacon ranges, IDENT clock samples.
// Oracles: exactly the reference scan's frames are accepted (fuzz_checks.h), a corrupted
// frame never is, and every range is within its limits and stamped before its reception.
#include <cmath>

#include "fuzz_checks.h"
#include "robot_driver/boards/beacon_board.h"

using namespace robot_driver;

namespace {
fuzz::Tally tally("beacon_frames");
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  ++tally.inputs;
  boards::BeaconBoardConfig c;
  c.receivers = 2;  // the thesis robot's (robot.yaml)
  c.emitters = 3;
  double last_receive = 0.0;
  boards::BeaconBoard board(c, [&](const boards::BeaconRangeOutput& r) {
    fuzz::require(r.receiver < c.receivers && r.emitter < 3, "receiver and emitter indices");
    fuzz::require(r.range >= 0.0 && r.range <= c.max_range, "range within limits");
    fuzz::require(fuzz::finite(r.stamp) && r.stamp <= last_receive + 1e-9,
                  "stamp never after reception");
  });
  fuzz::feedInChunks(data, size, [&](const uint8_t* d, std::size_t n, double t) {
    last_receive = t;
    board.onBytes(d, n, t);
  });
  fuzz::checkBoardStream(
      data, size, board, protocol::BoardId::kBeacon,
      [&] { return boards::BeaconBoard(c, [](const boards::BeaconRangeOutput&) {}); }, tally);
  return 0;
}
