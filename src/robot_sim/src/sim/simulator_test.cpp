#include "robot_sim/sim/simulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "../testing/test_worlds.h"

namespace robot_sim {
namespace {

namespace emu = robot_driver::emulation;

// Records every reading as text, so that two runs can be compared exactly.
class Recorder : public emu::ReadingSink, public SimObserver {
 public:
  void onWheels(const emu::WheelReading& r) override {
    wheels.push_back(r);
    log << "W" << r.stamp << ":" << r.left_count << "," << r.right_count << "," << r.left_speed
        << "\n";
  }
  void onCompass(const emu::CompassReading& r) override {
    compass.push_back(r);
    log << "C" << r.stamp << ":" << r.magnetic_heading_deg << "\n";
  }
  void onSonar(const emu::SonarReading& r) override {
    sonar.push_back(r);
    log << "S" << r.stamp << ":" << int(r.transducer) << "," << r.echo << "," << r.range << "\n";
  }
  void onTurret(const emu::TurretReading& r) override {
    turrets.push_back(r);
    log << "T" << r.stamp << ":" << int(r.turret) << "," << r.angle << "," << r.ranges[1] << "\n";
  }
  void onBeacon(const emu::BeaconReading& r) override {
    beacons.push_back(r);
    log << "B" << r.stamp << ":" << int(r.receiver) << int(r.emitter) << "," << r.range << "\n";
  }
  void onTruth(const TruthSample& s) override { truth.push_back(s); }
  void onCamera(const CameraFrame& f) override { frames.push_back(f.stamp); }
  void onFaults(const FaultState& s) override { faults.push_back(s); }

  std::vector<emu::WheelReading> wheels;
  std::vector<emu::CompassReading> compass;
  std::vector<emu::SonarReading> sonar;
  std::vector<emu::TurretReading> turrets;
  std::vector<emu::BeaconReading> beacons;
  std::vector<TruthSample> truth;
  std::vector<double> frames;
  std::vector<FaultState> faults;
  std::ostringstream log;
};

class SimulatorTest : public ::testing::Test {
 protected:
  RobotDescription robot = loadRobotDescription(testing::robotDescriptionFile());

  SimConfig config(uint64_t seed = 1) {
    SimConfig c = defaultSimConfig(robot);
    c.seed = seed;
    CameraParameters cam;
    cam.width = 32;
    cam.height = 24;
    c.cameras = {cam};
    return c;
  }
  WorldDescription worldWithRoute() {
    WorldDescription w = testing::roomWorld(10.0);
    w.start = {2, 2, 0};
    w.route.waypoints = {{{8, 2}, 0.8, 0.0}, {{8, 8}, 0.5, 0.0}, {{2, 8}, 1.0, 0.0}};
    return w;
  }
};

TEST_F(SimulatorTest, EverySensorRunsAtItsOwnRate) {
  Simulator sim(robot, config(), worldWithRoute());
  Recorder rec;
  sim.setReadingSink(&rec);
  sim.setObserver(&rec);
  sim.advanceTo(60.0 + 1e-9);
  EXPECT_EQ(rec.wheels.size(), 1200u);      // 20 Hz from 0.025 s
  EXPECT_EQ(rec.compass.size(), 60u);       // 1 Hz from 0.13 s
  EXPECT_EQ(rec.beacons.size(), 40u * 4u);  // every 1.5 s from 0.37 s, 2 receivers x 2 emitters
  EXPECT_NEAR(rec.sonar.size(), 60u * 12u, 12u);  // a full belt per second
  EXPECT_EQ(rec.turrets.size(), 2u * 100u);       // every 0.6 s, two turrets
  EXPECT_EQ(rec.frames.size(), 60u);
  EXPECT_EQ(rec.truth.size(), 3000u);  // 50 Hz from 0.02 s (to 60 s within rounding)
  // Readings carry the instant they were taken.
  for (std::size_t i = 1; i < rec.compass.size(); ++i)
    EXPECT_NEAR(rec.compass[i].stamp - rec.compass[i - 1].stamp, 1.0, 1e-9);
  EXPECT_NEAR(rec.sonar[1].stamp - rec.sonar[0].stamp, 1.0 / 12, 1e-9);
  EXPECT_EQ(sim.readingCounts().at("compass"), 60u);
  // The route drove the robot round the room without touching anything.
  EXPECT_EQ(sim.drive().collisions(), 0u);
  EXPECT_GT((rec.truth.back().pose.position() - Eigen::Vector2d(2, 2)).norm(), 3.0);
}

// The generic robot's IMU and GNSS receiver read the truth at their own instants.
class GenericSensors : public SimObserver {
 public:
  void onTruth(const TruthSample& s) override { truth.push_back(s); }
  void onImu(const ImuReading& r) override { imu.push_back(r); }
  void onGnss(const GnssReading& r) override { gnss.push_back(r); }
  std::vector<TruthSample> truth;
  std::vector<ImuReading> imu;
  std::vector<GnssReading> gnss;
};

TEST_F(SimulatorTest, TheGenericImuAndGnssAreOffUnlessEnabled) {
  Simulator off(robot, config(), worldWithRoute());
  GenericSensors none;
  off.setObserver(&none);
  off.advanceTo(5.0);
  EXPECT_TRUE(none.imu.empty());
  EXPECT_TRUE(none.gnss.empty());
  EXPECT_EQ(off.imu(), nullptr);

  SimConfig c = config();
  c.imu.enabled = c.gnss.enabled = true;
  c.imu.gyro_bias.setZero();
  Simulator sim(robot, c, worldWithRoute());
  GenericSensors rec;
  sim.setObserver(&rec);
  sim.advanceTo(40.0 + 1e-9);
  EXPECT_EQ(rec.imu.size(), 4000u);  // 100 Hz from 0.005 s
  EXPECT_EQ(rec.gnss.size(), 200u);  // 5 Hz from 0.1 s
  EXPECT_EQ(sim.readingCounts().at("imu"), 4000u);
  EXPECT_NEAR(rec.imu[1].stamp - rec.imu[0].stamp, 0.01, 1e-9);
  // Each reading against the truth sample of the same instant (GNSS at 0.1 + 0.2 k falls on
  // the 50 Hz truth): the fix within 5 sigma, the body rate back through the mount.
  const LocalTangentFrame frame(c.gnss.datum);
  double max_rate = 0.0;
  for (const auto& fix : rec.gnss) {
    const auto truth = std::find_if(rec.truth.begin(), rec.truth.end(), [&](const auto& s) {
      return std::abs(s.stamp - fix.stamp) < 1e-6;
    });
    ASSERT_NE(truth, rec.truth.end()) << fix.stamp;
    const Eigen::Vector3d e =
        frame.toEnu(fix.position) - antennaPosition(truth->pose, c.gnss.position);
    EXPECT_LT(e.head<2>().cwiseAbs().maxCoeff(), 5 * c.gnss.horizontal_stddev);
    EXPECT_LT(std::abs(e.z()), 5 * c.gnss.vertical_stddev);
  }
  // The yaw rate is constant within each 10 ms physics step, and IMU i at 0.005 + 0.01 i is in
  // the middle of one; truth k at 0.02 (k + 1) is on a step's edge, where the tick may run just
  // before or just after it, but the pose there is exact. So the two readings between truth k
  // and k + 1, back through the mount, average to the yaw turned between them over 20 ms.
  const double sigma = sim.imu()->gyroStddev();
  for (std::size_t k = 0; k + 1 < rec.truth.size() && 2 * k + 3 < rec.imu.size(); ++k) {
    const ImuReading& a = rec.imu[2 * k + 2];
    const ImuReading& b = rec.imu[2 * k + 3];
    ASSERT_NEAR(a.stamp - rec.truth[k].stamp, 0.005, 1e-6);
    ASSERT_NEAR(rec.truth[k + 1].stamp - b.stamp, 0.005, 1e-6);
    const double measured =
        (sim.imu()->mount() * (a.angular_velocity + b.angular_velocity)).z() / 2;
    const double turned = wrapAngle(rec.truth[k + 1].pose.yaw - rec.truth[k].pose.yaw);
    EXPECT_NEAR(measured, turned / 0.02, 5 * sigma / std::sqrt(2.0)) << k;
    max_rate = std::max(max_rate, std::abs(rec.truth[k].angular));
  }
  EXPECT_GT(max_rate, 0.3);  // the route turned: the check saw a yaw rate
}

TEST_F(SimulatorTest, ASeedReproducesARunExactlyWhateverTheStepping) {
  Simulator a(robot, config(7), worldWithRoute()), b(robot, config(7), worldWithRoute()),
      c(robot, config(8), worldWithRoute());
  Recorder ra, rb, rc;
  a.setReadingSink(&ra);
  b.setReadingSink(&rb);
  c.setReadingSink(&rc);
  a.advanceTo(30.0);
  for (int i = 1; i <= 3000; ++i) b.advanceTo(i * 0.01);  // advanced in small steps instead
  c.advanceTo(30.0);
  EXPECT_EQ(ra.log.str(), rb.log.str());
  EXPECT_NE(ra.log.str(), rc.log.str());
  EXPECT_DOUBLE_EQ(a.drive().pose().x, b.drive().pose().x);
}

TEST_F(SimulatorTest, ScheduledFaultsHappenAsScheduled) {
  const FaultSchedule faults({{"compass", FaultType::kSilent, 10, 20},
                              {"beacon_rx_left", FaultType::kBias, 5, 15, 0.5},
                              {"sonar_belt_00", FaultType::kStuck, 30, 40},
                              {"beacons", FaultType::kLinkCut, 25, 35, 0, LinkDirection::kBoth}});
  WorldDescription w = testing::roomWorld(10.0);  // the robot stays still in the middle
  Simulator sim(robot, config(), w, faults);
  Simulator clean(robot, config(), w);
  Recorder rec, ref;
  sim.setReadingSink(&rec);
  sim.setObserver(&rec);
  clean.setReadingSink(&ref);
  sim.advanceTo(45.0);
  clean.advanceTo(45.0);
  for (const auto& r : rec.compass) EXPECT_FALSE(r.stamp >= 10 && r.stamp < 20) << r.stamp;
  EXPECT_EQ(rec.compass.size(), ref.compass.size() - 10);
  // The bias applies to the left receiver only, within its interval.
  ASSERT_EQ(rec.beacons.size(), ref.beacons.size());
  for (std::size_t i = 0; i < rec.beacons.size(); ++i) {
    const double d = rec.beacons[i].range - ref.beacons[i].range;
    const bool biased =
        rec.beacons[i].receiver == 0 && rec.beacons[i].stamp >= 5 && rec.beacons[i].stamp < 15;
    EXPECT_NEAR(d, biased ? 0.5 : 0.0, 1e-12) << "reading " << i;
  }
  // Stuck: transducer 0 repeats its last reading from t = 30 to 40.
  std::vector<double> during;
  for (const auto& r : rec.sonar)
    if (r.transducer == 0 && r.stamp >= 30 && r.stamp < 40) during.push_back(r.range);
  ASSERT_GE(during.size(), 9u);
  for (double v : during) EXPECT_DOUBLE_EQ(v, during.front());
  // The observer hears of every change, with the link state.
  ASSERT_GE(rec.faults.size(), 9u);
  bool saw_cut = false;
  for (const auto& s : rec.faults)
    for (const auto& l : s.links)
      if (l.name == "beacons" && !l.incoming_up) {
        saw_cut = true;
        EXPECT_GE(s.stamp, 25.0);
        EXPECT_LT(s.stamp, 35.0);
        EXPECT_FALSE(l.outgoing_up);
      }
  EXPECT_TRUE(saw_cut);
  // The compass's own noise is unaffected by the fault around it.
  EXPECT_DOUBLE_EQ(rec.compass.back().magnetic_heading_deg,
                   ref.compass.back().magnetic_heading_deg);
}

TEST_F(SimulatorTest, RejectsFaultsOnUnknownSensors) {
  const FaultSchedule faults({{"gyroscope", FaultType::kSilent, 1, 2}});
  EXPECT_THROW(Simulator(robot, config(), testing::roomWorld(), faults), std::invalid_argument);
}

TEST_F(SimulatorTest, FollowsVelocityCommandsAndStopsWithoutThem) {
  SimConfig c = config();
  c.motion.slip_stddev = 0.0;
  c.motion.speed_noise_stddev = 0.0;
  Simulator sim(robot, c, testing::roomWorld(10.0));
  EXPECT_FALSE(sim.routeActive());
  for (int i = 0; i < 20; ++i) {  // 0.5 m/s for 2 s, a command every 0.1 s
    EXPECT_TRUE(sim.commandVelocity(0.5, 0.0));
    sim.advanceTo(sim.time() + 0.1);
  }
  EXPECT_NEAR(sim.drive().linearVelocity(), 0.5, 1e-3);
  EXPECT_NEAR(sim.drive().pose().x, 5.0 + 1.0 - 0.5 * 0.15, 0.02);
  sim.advanceTo(sim.time() + 3.0);  // the watchdog stops the wheels
  EXPECT_NEAR(sim.drive().linearVelocity(), 0.0, 1e-6);
  EXPECT_FALSE(sim.commandVelocity(NAN, 0.0));
  sim.onWheelSpeeds(INFINITY, 0.0);
  EXPECT_EQ(sim.rejectedCommands(), 2u);
  sim.onTurretPointTo(5, 0.0);  // no such turret
  EXPECT_EQ(sim.rejectedCommands(), 3u);
}

TEST_F(SimulatorTest, TheRouteHasTheWheelsWhileItRuns) {
  Simulator sim(robot, config(), worldWithRoute());
  EXPECT_TRUE(sim.routeActive());
  EXPECT_FALSE(sim.commandVelocity(0.2, 0.0));
  sim.onWheelSpeeds(0.1, 0.1);
  EXPECT_EQ(sim.ignoredCommands(), 2u);
}

TEST_F(SimulatorTest, BoardCommandsReachTheTurretsAndTheBelt) {
  Simulator sim(robot, config(), testing::roomWorld(10.0));
  Recorder rec;
  sim.setReadingSink(&rec);
  sim.onTurretPointTo(0, degToRad(90));
  sim.onSonarMode(emu::SonarPattern::kFrontOnly, 4.0);
  sim.advanceTo(3.0);
  EXPECT_NEAR(sim.turrets()[0].mechanism().angle(), degToRad(90), 1e-9);
  ASSERT_EQ(rec.turrets.back().turret, 1);  // the rear one fired last, and did not turn
  EXPECT_DOUBLE_EQ(rec.turrets.back().angle, 0.0);
  EXPECT_NEAR(rec.turrets[rec.turrets.size() - 2].angle, degToRad(90), 1e-9);
  EXPECT_EQ(sim.belt().pattern(), emu::SonarPattern::kFrontOnly);
  sim.onTurretReset(0);
  sim.advanceTo(4.0);
  EXPECT_DOUBLE_EQ(sim.turrets()[0].mechanism().angle(), 0.0);
}

}  // namespace
}  // namespace robot_sim
