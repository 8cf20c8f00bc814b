// The sonar board's byte stream: frame decoder, belt and turret echoes, turret positions,
// acknowledgements. Oracles: exactly the reference scan's frames are accepted
// (fuzz_checks.h), a corrupted frame never is, and every output field is in range.
#include <cmath>

#include "fuzz_checks.h"
#include "robot_driver/boards/sonar_board.h"

using namespace robot_driver;

namespace {
fuzz::Tally tally("sonar_frames");
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  ++tally.inputs;
  const auto angle_ok = [](double a) { return a >= 0.0 && a < 2.0 * M_PI; };
  // The thesis robot's layout (robot.yaml): 12 transducers, two turrets of three receivers.
  boards::SonarBoardConfig config;
  config.belt_transducers = 12;
  config.turret_receivers = {3, 3};
  boards::SonarBoard board(
      config, boards::SonarBoard::Outputs{
                  [&](const boards::BeltEcho& e) {
                    fuzz::require(e.transducer < config.belt_transducers && e.range >= 0.0 &&
                                      e.range <= 65.535,
                                  "belt echo fields");
                  },
                  [&](const boards::TurretEcho& e) {
                    fuzz::require(e.turret < config.turret_receivers.size() && angle_ok(e.angle),
                                  "turret echo fields");
                    fuzz::require(e.echo.size() == config.turret_receivers[e.turret] &&
                                      e.range.size() == e.echo.size(),
                                  "one range per receiver of the turret");
                    for (double r : e.range) fuzz::require(r >= 0.0 && r <= 65.535, "turret range");
                  },
                  [&](const boards::TurretPosition& p) {
                    fuzz::require(p.turret < config.turret_receivers.size() && angle_ok(p.angle),
                                  "turret position fields");
                  }});
  // Commands in flight, so that acknowledgements in the input can match them.
  uint8_t sequence = 0;
  for (int i = 0; i < 4; ++i)
    (void)board.modeCommand(protocol::BeltPattern::kCircular, 2.0, &sequence);
  fuzz::feedInChunks(data, size,
                     [&](const uint8_t* d, std::size_t n, double t) { board.onBytes(d, n, t); });
  fuzz::checkBoardStream(
      data, size, board, protocol::BoardId::kSonar,
      [] {
        return boards::SonarBoard({}, boards::SonarBoard::Outputs{{}, {}, {}});
      },
      tally);
  if (size == 0) return 0;
  double rounded = 0.0;
  (void)board.turretPointCommand(1, data[0] * 0.1 - 10.0, &rounded, &sequence);
  fuzz::require(angle_ok(rounded), "rounded turret angle in [0, 2 pi)");
  return 0;
}
