// The motor/encoder board's byte stream: frame decoder, wheel samples, counter tracking,
// odometry. Oracles: the decoder and the board accept exactly the frames the reference
// scan finds (fuzz_checks.h), a corrupted frame is never accepted, and the outputs stay
// physical.
#include <cmath>

#include "fuzz_checks.h"
#include "robot_driver/boards/encoder_board.h"

using namespace robot_driver;

namespace {

fuzz::Tally tally("encoder_frames");

boards::EncoderBoardConfig config() {
  boards::EncoderBoardConfig c;
  c.counts_per_revolution = 2000;
  c.limits.counts_per_metre = 2000 / (2 * M_PI * 0.1);
  c.limits.max_speed = 1.0;
  c.noise.quantisation_variance = 1e-9;
  return c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  ++tally.inputs;
  const boards::EncoderBoardConfig c = config();
  int64_t last_left = 0;
  bool have_last = false;
  double worst_step = 0.0;
  boards::EncoderBoard board(
      c, boards::EncoderBoard::Outputs{
             [&](const boards::WheelState& w) {
               if (have_last)
                 worst_step = std::max(worst_step, std::fabs(double(w.left - last_left)));
               last_left = w.left;
               have_last = true;
             },
             [&](const boards::OdometryStep& o) {
               for (double v : o.increment.covariance) fuzz::require(fuzz::finite(v), "finite cov");
               fuzz::require(o.increment.covariance[0] >= 0 && o.increment.covariance[8] >= 0,
                             "non-negative variances");
               fuzz::require(fuzz::finite(o.pose.x) && fuzz::finite(o.pose.y) &&
                                 o.pose.yaw > -M_PI && o.pose.yaw <= M_PI,
                             "pose finite, yaw in (-pi, pi]");
             }});
  fuzz::feedInChunks(data, size,
                     [&](const uint8_t* d, std::size_t n, double t) { board.onBytes(d, n, t); });
  // The board clock in a frame can claim any interval; a step is still bounded by the
  // 32-bit board time span at the glitch limit (1.5 m/s x 4295 s x 3183 counts/m).
  fuzz::require(worst_step < 2.1e7, "count step within the physical limit");
  fuzz::checkBoardStream(
      data, size, board, protocol::BoardId::kMotor,
      [&] {
        return boards::EncoderBoard(c, boards::EncoderBoard::Outputs{{}, {}});
      },
      tally);
  if (size > 0) (void)board.wheelSpeedCommand(data[0] * 0.01, -0.5);
  return 0;
}
