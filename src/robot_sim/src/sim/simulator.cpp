#include "robot_sim/sim/simulator.h"

#include <cmath>
#include <stdexcept>

namespace robot_sim {
namespace {

// Order of events at the same instant: physics first, then control, then measurements.
constexpr int kPhysics = 0;
constexpr int kControl = 1;
constexpr int kFaults = 2;
constexpr int kMeasure = 3;
constexpr int kTruth = 4;

std::vector<MovingObstacle> obstaclesOf(const WorldDescription& w) {
  std::vector<MovingObstacle> obstacles;
  for (const auto& spec : w.moving_obstacles) obstacles.emplace_back(spec);
  return obstacles;
}

}  // namespace

Simulator::Simulator(RobotDescription robot, SimConfig config, WorldDescription world,
                     FaultSchedule faults)
    : robot_(std::move(robot)),
      config_(std::move(config)),
      description_(std::move(world)),
      faults_(std::move(faults)),
      world_(description_.truth, config_.surfaces, obstaclesOf(description_),
             description_.magnetic),
      drive_(robot_, config_.motion, description_.start, config_.seed),
      wheel_board_(robot_, config_.wheel_board, config_.seed),
      compass_(robot_, config_.compass, config_.seed),
      beacons_(robot_, config_.beacons, description_.emitters, config_.seed),
      belt_(robot_, config_.belt, config_.pattern, config_.seed) {
  world_.setWallHeight(description_.wall_height);
  for (std::size_t i = 0; i < robot_.turrets.units.size(); ++i)
    turrets_.emplace_back(robot_, i, config_.turret, config_.turret_mechanism, config_.seed);
  for (const auto& c : config_.cameras) cameras_.emplace_back(c, config_.seed);
  if (config_.imu.enabled) imu_.emplace(config_.imu, config_.seed);
  if (config_.gnss.enabled) gnss_.emplace(config_.gnss, config_.seed);
  if (config_.route_enabled && !description_.route.waypoints.empty())
    route_.emplace(description_.route, config_.route, robot_.wheels.track, robot_.wheels.max_speed);
  const std::set<std::string> links(config_.links.begin(), config_.links.end());
  faults_.validate(sensorNames(), links);
  compass_.start(drive_.pose(), world_.magnetic());
  schedule();
}

void Simulator::setObserver(SimObserver* observer) {
  observer_ = observer;
  if (observer_) observer_->onFaults(faultState());
}

std::set<std::string> Simulator::sensorNames() const {
  std::set<std::string> names{"wheels",     "encoders", "dynamos", "compass", "beacons",
                              "sonar_belt", "sonar",    "turrets", "cameras"};
  for (const auto& r : robot_.beacon_receivers.units) names.insert(r.name);
  for (std::size_t i = 0; i < belt_.size(); ++i)
    names.insert(belt_.faultName(static_cast<uint8_t>(i)));
  for (const auto& t : robot_.turrets.units) {
    names.insert(t.name);
    for (const auto& rx : t.receivers) names.insert(t.name + "_" + rx.name);
  }
  for (const auto& c : cameras_) names.insert(c.faultName());
  return names;
}

void Simulator::schedule() {
  const double step = config_.physics_step;
  events_.every(0.0, step, kPhysics, [this](double t) { physicsTick(t); });
  if (route_)
    events_.every(0.0, config_.route.control_period, kControl, [this](double t) {
      if (!route_->finished()) {
        double left, right;
        route_->control(t, drive_.pose(), left, right);
        drive_.command(left, right);
        last_command_ = t;
      }
    });
  events_.every(config_.wheel_phase, 1.0 / robot_.encoders.read_rate, kMeasure, [this](double t) {
    if (auto r = wheel_board_.read(context(t))) {
      ++counts_["wheels"];
      if (sink_) sink_->onWheels(*r);
    }
  });
  events_.every(config_.compass_phase, 1.0 / robot_.compass.rate, kMeasure, [this](double t) {
    if (auto r = compass_.read(context(t))) {
      ++counts_["compass"];
      if (sink_) sink_->onCompass(*r);
    }
  });
  if (!robot_.beacon_receivers.units.empty())
    events_.every(config_.beacon_phase, 1.0 / robot_.beacon_receivers.rate, kMeasure,
                  [this](double t) {
                    for (const auto& r : beacons_.read(context(t))) {
                      ++counts_["beacons"];
                      if (sink_) sink_->onBeacon(r);
                    }
                  });
  events_.every(config_.belt_phase, 1.0 / robot_.sonar_belt.rate, kMeasure,
                [this](double t) { fireBeltCycle(t); });
  for (std::size_t i = 0; i < turrets_.size(); ++i) {
    // Unless sim.yaml says otherwise, the turrets fire evenly spread over their period.
    const double period = 1.0 / robot_.turrets.rate;
    const double phase = i < config_.turret_phases.size()
                             ? config_.turret_phases[i]
                             : config_.first_turret_phase + period * i / turrets_.size();
    events_.every(phase, period, kMeasure, [this, i](double t) {
      if (auto r = turrets_[i].fire(context(t))) {
        ++counts_[turrets_[i].name()];
        if (sink_) sink_->onTurret(*r);
      }
    });
  }
  for (std::size_t i = 0; i < cameras_.size(); ++i)
    events_.every(config_.camera_phase, 1.0 / cameras_[i].parameters().rate, kMeasure,
                  [this, i](double t) {
                    if (auto frame = cameras_[i].capture(context(t))) {
                      ++counts_[cameras_[i].faultName()];
                      if (observer_) observer_->onCamera(*frame);
                    }
                  });
  if (imu_)
    events_.every(config_.imu.phase, 1.0 / config_.imu.rate, kMeasure, [this](double t) {
      const ImuReading r = imu_->read(t, drive_.pose().yaw, drive_.angularVelocity());
      ++counts_["imu"];
      if (observer_) observer_->onImu(r);
    });
  if (gnss_)
    events_.every(config_.gnss.phase, 1.0 / config_.gnss.rate, kMeasure, [this](double t) {
      const GnssReading r = gnss_->read(t, drive_.pose());
      ++counts_["gnss"];
      if (observer_) observer_->onGnss(r);
    });
  for (double t : faults_.transitions())
    events_.at(t, kFaults, [this](double) {
      if (observer_) observer_->onFaults(faultState());
    });
  events_.every(1.0 / config_.truth_rate, 1.0 / config_.truth_rate, kTruth, [this](double) {
    if (observer_) observer_->onTruth(truth());
  });
}

void Simulator::fireBeltCycle(double t) {
  const std::vector<uint8_t> order = belt_.nextCycle();
  if (order.empty()) return;
  const double spacing = 1.0 / robot_.sonar_belt.rate / order.size();
  for (std::size_t k = 0; k < order.size(); ++k) {
    const uint8_t transducer = order[k];
    auto fire = [this, transducer](double when) {
      if (auto r = belt_.fire(transducer, context(when))) {
        ++counts_["sonar_belt"];
        if (sink_) sink_->onSonar(*r);
      }
    };
    if (k == 0)
      fire(t);
    else
      events_.at(t + k * spacing, kMeasure, fire);
  }
}

void Simulator::advanceTo(double t) {
  if (!std::isfinite(t)) return;
  while (events_.nextTime() <= t) {
    const double next = events_.nextTime();
    integrate(next - t_);
    t_ = std::max(t_, next);
    events_.runNext();
  }
  integrate(t - t_);
  t_ = std::max(t_, t);
}

void Simulator::integrate(double dt) {
  if (dt <= 0.0) return;
  drive_.integrate(dt);
  compass_.integrate(dt, drive_.pose(), world_.magnetic());
  for (auto& turret : turrets_) turret.advance(dt);
}

void Simulator::physicsTick(double t) {
  world_.update(t);
  // Setpoint watchdog (thesis 6.2.2): without commands the wheels stop.
  if (!routeActive() && t - last_command_ > config_.command_timeout &&
      (drive_.commandedLeft() != 0.0 || drive_.commandedRight() != 0.0))
    drive_.command(0.0, 0.0);
  drive_.tick(config_.physics_step, world_);
}

void Simulator::command(double left, double right) {
  if (!std::isfinite(left) || !std::isfinite(right)) {
    ++rejected_commands_;
    return;
  }
  if (routeActive()) {
    ++ignored_commands_;  // the scripted route has the wheels
    return;
  }
  drive_.command(left, right);
  last_command_ = t_;
}

void Simulator::onWheelSpeeds(double left, double right) { command(left, right); }

bool Simulator::commandVelocity(double linear, double angular) {
  if (!std::isfinite(linear) || !std::isfinite(angular)) {
    ++rejected_commands_;
    return false;
  }
  double left, right;
  wheelSpeedsFor(linear, angular, robot_.wheels.track, robot_.wheels.max_speed, left, right);
  const uint64_t ignored = ignored_commands_;
  command(left, right);
  return ignored == ignored_commands_;
}

void Simulator::onSonarMode(robot_driver::emulation::SonarPattern pattern, double max_range) {
  belt_.setMode(pattern, max_range);
}

void Simulator::onTurretReset(uint8_t turret) {
  if (turret < turrets_.size())
    turrets_[turret].reset();
  else
    ++rejected_commands_;
}

void Simulator::onTurretPointTo(uint8_t turret, double angle) {
  if (turret < turrets_.size() && std::isfinite(angle))
    turrets_[turret].pointTo(angle);
  else
    ++rejected_commands_;
}

FaultState Simulator::faultState() const {
  return {t_, faults_.activeAt(t_), faults_.links(config_.links, t_)};
}

TruthSample Simulator::truth() const {
  TruthSample s;
  s.stamp = t_;
  s.pose = drive_.pose();
  s.linear = drive_.linearVelocity();
  s.angular = drive_.angularVelocity();
  s.left_rim = drive_.leftRimSpeed();
  s.right_rim = drive_.rightRimSpeed();
  s.obstacles = world_.obstaclePoses();
  s.collisions = drive_.collisions();
  s.blocked = drive_.blocked();
  return s;
}

}  // namespace robot_sim
