#include "robot_driver/boards/sonar_board.h"

#include <algorithm>
#include <cmath>

namespace robot_driver {
namespace boards {

namespace p = protocol;

SonarBoard::SonarBoard(const SonarBoardConfig& config, Outputs outputs)
    : config_(config),
      outputs_(std::move(outputs)),
      steps_(config.turret_step_deg),
      link_(p::BoardId::kSonar, config.link,
            [this](const p::Frame& f, double t) { onFrame(f, t); }) {}

void SonarBoard::onBytes(const uint8_t* data, std::size_t size, double receive_time) {
  link_.onBytes(data, size, receive_time);
}

void SonarBoard::onFrame(const p::Frame& f, double receive_time) {
  const auto bad = [&](const char* what, p::PayloadError e) {
    link_.reject(std::string(what) + ": " + p::payloadErrorName(e));
  };
  switch (f.type) {
    case p::msg::kBeltEcho: {
      const auto d = p::decodeBeltEcho(f.payload);
      if (!d.ok()) return bad("BELT_ECHO", d.error);
      if (d.value->transducer >= config_.belt_transducers) {
        return link_.reject("BELT_ECHO: transducer " + std::to_string(d.value->transducer) +
                            " is not in robot.yaml");
      }
      BeltEcho e;
      e.stamp = link_.stamp(d.value->time_us, receive_time);
      e.transducer = d.value->transducer;
      e.echo = d.value->echo;
      e.range = d.value->range_mm * 1e-3;
      if (outputs_.on_belt) outputs_.on_belt(e);
      return;
    }
    case p::msg::kTurretEcho: {
      const auto d = p::decodeTurretEcho(f.payload);
      if (!d.ok()) return bad("TURRET_ECHO", d.error);
      if (!knownTurret(d.value->turret, "TURRET_ECHO")) return;
      if (d.value->echo.size() != config_.turret_receivers[d.value->turret]) {
        return link_.reject("TURRET_ECHO: " + std::to_string(d.value->echo.size()) +
                            " receivers, robot.yaml has " +
                            std::to_string(config_.turret_receivers[d.value->turret]));
      }
      if (d.value->step >= steps_.stepsPerRevolution()) {
        return link_.reject("TURRET_ECHO: step beyond one revolution");
      }
      TurretEcho e;
      e.stamp = link_.stamp(d.value->time_us, receive_time);
      e.turret = d.value->turret;
      e.angle = steps_.angleOf(d.value->step);
      e.echo = d.value->echo;
      for (uint16_t mm : d.value->range_mm) e.range.push_back(mm * 1e-3);
      if (outputs_.on_turret) outputs_.on_turret(e);
      return;
    }
    case p::msg::kTurretPosition: {
      const auto d = p::decodeTurretPosition(f.payload);
      if (!d.ok()) return bad("TURRET_POSITION", d.error);
      if (!knownTurret(d.value->turret, "TURRET_POSITION")) return;
      if (d.value->step >= steps_.stepsPerRevolution()) {
        return link_.reject("TURRET_POSITION: step beyond one revolution");
      }
      TurretPosition pos;
      pos.stamp = link_.stamp(d.value->time_us, receive_time);
      pos.turret = d.value->turret;
      pos.angle = steps_.angleOf(d.value->step);
      pos.moving = d.value->state == p::TurretState::kMoving;
      if (outputs_.on_position) outputs_.on_position(pos);
      return;
    }
    default:
      link_.reject("unknown message type " + std::to_string(f.type));
  }
}

bool SonarBoard::knownTurret(uint8_t turret, const char* message) {
  if (turret < config_.turret_receivers.size()) return true;
  link_.reject(std::string(message) + ": turret " + std::to_string(turret) +
               " is not in robot.yaml");
  return false;
}

std::vector<uint8_t> SonarBoard::modeCommand(p::BeltPattern pattern, double max_range,
                                             uint8_t* sequence) {
  p::SonarMode m;
  m.pattern = pattern;
  m.max_range_mm = static_cast<uint16_t>(std::clamp(std::lround(max_range * 1000.0), 1L, 65535L));
  return link_.command(p::msg::kSetSonarMode, p::encode(m), true, sequence);
}

std::vector<uint8_t> SonarBoard::turretResetCommand(uint8_t turret, uint8_t* sequence) {
  return link_.command(p::msg::kTurretReset, p::encode(p::TurretReset{turret}), true, sequence);
}

std::vector<uint8_t> SonarBoard::turretPointCommand(uint8_t turret, double angle, double* rounded,
                                                    uint8_t* sequence) {
  const uint16_t step = steps_.stepOf(angle);
  if (rounded != nullptr) *rounded = steps_.angleOf(step);
  return link_.command(p::msg::kTurretPoint, p::encode(p::TurretPoint{turret, step}), true,
                       sequence);
}

std::vector<uint8_t> SonarBoard::identRequest() { return link_.identRequest(); }

}  // namespace boards
}  // namespace robot_driver
