// rostest node (test/robot_driver_emulated.test): the real driver reads the board emulators
// over pseudo-terminals. The test feeds known readings into BoardEmulators and checks what
// the driver publishes: counts through wraps at maximum speed in both directions, odometry,
// compass yaw with deviation and variation, belt and turret ranges, beacon ranges with
// their measurement stamps, the sonar services, cmd_vel, and the diagnostics of corrupted
// input. The boards' clock runs 1234.5 s ahead of ROS time, so stamps prove the driver
// recovers measurement times from board time.
//
// test/robot_driver_board_subset.test runs the BoardSubset tests instead: a robot with only
// the encoder and compass boards (sonar not configured, the beacon board's device missing),
// a reconnection of the encoder link, and a wrong-typed parameter.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <fusion_msgs/BeaconRange.h>
#include <fusion_msgs/CompassHeading.h>
#include <fusion_msgs/OdometryIncrement.h>
#include <fusion_msgs/SetSonarMode.h>
#include <fusion_msgs/TurretCommand.h>
#include <fusion_msgs/WheelTicks.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/Range.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "robot_driver/emulation/board_emulators.h"
#include "robot_driver/nmea/sentence.h"
#include "robot_driver/protocol/board_messages.h"
#include "robot_driver/protocol/frame.h"

namespace em = robot_driver::emulation;
namespace p = robot_driver::protocol;

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kCountsPerMetre = 2000.0 / (2.0 * M_PI * 0.10);  // robot.yaml

// Everything a subscriber received, for any message type.
template <typename M>
class Inbox {
 public:
  void subscribe(ros::NodeHandle& nh, const std::string& topic) {
    sub_ = nh.subscribe<M>(topic, 1000, [this](const boost::shared_ptr<const M>& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      messages_.push_back(*m);
    });
  }
  std::vector<M> all() {
    std::lock_guard<std::mutex> lock(mutex_);
    return messages_;
  }
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    messages_.clear();
  }
  std::size_t size() {
    std::lock_guard<std::mutex> lock(mutex_);
    return messages_.size();
  }

 private:
  std::mutex mutex_;
  std::vector<M> messages_;
  ros::Subscriber sub_;
};

// The last joint state whose first joint is `first`.
std::optional<sensor_msgs::JointState> jointState(const std::vector<sensor_msgs::JointState>& all,
                                                  const std::string& first) {
  for (auto it = all.rbegin(); it != all.rend(); ++it)
    if (!it->name.empty() && it->name[0] == first) return *it;
  return std::nullopt;
}

struct Commands : em::BoardCommandListener {
  std::mutex mutex;
  std::vector<std::pair<double, double>> speeds;
  std::vector<std::pair<em::SonarPattern, double>> modes;
  std::vector<std::pair<uint8_t, double>> points;
  std::vector<uint8_t> resets;
  void onWheelSpeeds(double l, double r) override {
    std::lock_guard<std::mutex> lock(mutex);
    speeds.emplace_back(l, r);
  }
  void onSonarMode(em::SonarPattern pattern, double range) override {
    std::lock_guard<std::mutex> lock(mutex);
    modes.emplace_back(pattern, range);
  }
  void onTurretReset(uint8_t t) override {
    std::lock_guard<std::mutex> lock(mutex);
    resets.push_back(t);
  }
  void onTurretPointTo(uint8_t t, double a) override {
    std::lock_guard<std::mutex> lock(mutex);
    points.emplace_back(t, a);
  }
};

bool waitFor(const std::function<bool()>& done, double seconds = 10.0) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && !done() && ros::WallTime::now() < deadline) {
    ros::WallDuration(0.01).sleep();
  }
  return done();
}

// The emulators, their poll thread and the inboxes, shared by all tests.
struct Bench {
  Commands commands;
  std::unique_ptr<em::BoardEmulators> emulators;
  std::thread poller;
  std::atomic<bool> running{true};
  Inbox<fusion_msgs::WheelTicks> ticks;
  Inbox<sensor_msgs::JointState> joints;  // wheels and turrets, for robot_state_publisher
  Inbox<fusion_msgs::OdometryIncrement> increments;
  Inbox<nav_msgs::Odometry> odometry;
  Inbox<sensor_msgs::Imu> imu;
  Inbox<fusion_msgs::CompassHeading> headings;
  std::map<std::string, Inbox<sensor_msgs::Range>> ranges;
  Inbox<fusion_msgs::BeaconRange> beacons;
  std::mutex diagnostics_mutex;
  std::map<std::string, diagnostic_msgs::DiagnosticStatus> diagnostics;
  ros::Subscriber diagnostics_sub;

  std::string port_dir;
  std::vector<std::string> boards;  // the devices the emulators provide

  // The emulators, with links only for `boards` (the other devices are missing).
  void startEmulators() {
    em::EmulatorOptions options;
    for (em::Board b : em::kAllBoards) {
      const std::string name = em::boardName(b);
      if (std::find(boards.begin(), boards.end(), name) != boards.end()) {
        options.links[b] = port_dir + "/" + name;
      }
    }
    options.board_clock_offset = 1234.5;
    options.turrets = 2;  // robot.yaml's
    options.clock = [] { return ros::Time::now().toSec(); };
    emulators = std::make_unique<em::BoardEmulators>(&commands, options);
    running = true;
    poller = std::thread([this] {
      while (running) {
        emulators->poll();
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    });
  }
  void stopEmulators() {
    running = false;
    if (poller.joinable()) poller.join();
    emulators.reset();  // closes the ptys: the driver sees its devices fail
  }

  void start(ros::NodeHandle& nh, const std::string& dir, const std::vector<std::string>& with) {
    port_dir = dir;
    boards = with;
    ::mkdir(port_dir.c_str(), 0755);
    startEmulators();
    ticks.subscribe(nh, "wheels/ticks");
    joints.subscribe(nh, "joint_states");
    increments.subscribe(nh, "odometry/increment");
    odometry.subscribe(nh, "odometry/wheel");
    imu.subscribe(nh, "compass/imu");
    headings.subscribe(nh, "compass/heading");
    for (const char* topic : {"sonar/belt_03", "sonar/belt_07", "sonar/turret_rear/rx_left",
                              "sonar/turret_rear/rx_centre", "sonar/turret_rear/rx_right"}) {
      ranges[topic].subscribe(nh, topic);
    }
    beacons.subscribe(nh, "beacons/ranges");
    diagnostics_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 100, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(diagnostics_mutex);
          for (const auto& s : m->status) diagnostics[s.name] = s;
        });
  }
  void stop() { stopEmulators(); }
  diagnostic_msgs::DiagnosticStatus status(const std::string& device) {
    std::lock_guard<std::mutex> lock(diagnostics_mutex);
    const auto it = diagnostics.find("robot_driver: " + device);
    return it == diagnostics.end() ? diagnostic_msgs::DiagnosticStatus() : it->second;
  }
  // A value of the driver's latest diagnostic status for `device`, or "".
  std::string diagnostic(const std::string& device, const std::string& key) {
    std::lock_guard<std::mutex> lock(diagnostics_mutex);
    const auto it = diagnostics.find("robot_driver: " + device);
    if (it == diagnostics.end()) return "";
    for (const auto& kv : it->second.values) {
      if (kv.key == key) return kv.value;
    }
    return "";
  }
  uint64_t diagnosticCount(const std::string& device, const std::string& key) {
    const std::string v = diagnostic(device, key);
    return v.empty() ? 0 : std::stoull(v);
  }
};

Bench* bench = nullptr;

double now() { return ros::Time::now().toSec(); }

TEST(EmulatedDriver, AllFourDevicesConnect) {
  for (const char* device : {"encoders", "compass", "sonar", "beacons"}) {
    EXPECT_TRUE(waitFor([&] { return bench->diagnostic(device, "connected") == "True"; }, 20.0))
        << device << " never connected";
  }
  ros::WallDuration(0.3).sleep();  // past the driver's discard of stale bytes at connection
}

TEST(EmulatedDriver, CountsFollowWrapsAtMaximumSpeedBothWaysAndOdometryAdds) {
  // 2 s forward at the maximum speed (1 m/s, 159 counts per reading), starting 536 counts
  // below the wrap, then 2 s backward: the counters wrap both ways.
  const double v = 1.0, rate = 20.0;
  const int64_t start = 65000;
  std::vector<int64_t> truth;  // count of both wheels at reading i
  std::vector<double> stamps;
  const double t0 = now();
  for (int i = 0; i < 80; ++i) {
    const double speed = i < 40 ? v : -v;
    const int64_t count =
        truth.empty() ? start : truth.back() + std::llround(speed * kCountsPerMetre / rate);
    truth.push_back(count);
    em::WheelReading r;
    r.stamp = t0 + i / rate;
    stamps.push_back(r.stamp);
    r.left_count = r.right_count = static_cast<uint16_t>(static_cast<uint64_t>(count));
    r.left_speed = r.right_speed = speed;
    // Real time: the driver's transport sees the readings as they come.
    const double wait = r.stamp - now();
    if (wait > 0) ros::WallDuration(wait).sleep();
    bench->emulators->onWheels(r);
  }
  ASSERT_TRUE(waitFor([&] {
    const auto t = bench->ticks.all();
    return !t.empty() && std::fabs(t.back().header.stamp.toSec() - stamps.back()) < 0.02;
  }));
  const auto ticks = bench->ticks.all();
  // Match every message to the reading it came from by its stamp: measurement time.
  int matched = 0, first = -1, last = -1;
  int64_t first_left = 0;
  for (const auto& m : ticks) {
    const int i = static_cast<int>(std::lround((m.header.stamp.toSec() - t0) * rate));
    if (i < 0 || i >= static_cast<int>(truth.size())) continue;
    EXPECT_NEAR(m.header.stamp.toSec(), stamps[i], 0.02) << "stamp of reading " << i;
    EXPECT_EQ(m.left_raw, static_cast<uint16_t>(static_cast<uint64_t>(truth[i])));
    if (first < 0) {
      first = i;
      first_left = m.left;
    }
    EXPECT_EQ(m.left - first_left, truth[i] - truth[first]) << "reading " << i;
    EXPECT_EQ(m.right - m.left, ticks.front().right - ticks.front().left);
    last = i;
    ++matched;
  }
  EXPECT_GE(matched, 75);
  EXPECT_EQ(last, 79);
  EXPECT_EQ(ticks.back().glitches, 0u);
  // Forward then backward by the same amount: odometry back near where it started.
  const auto odom = bench->odometry.all();
  ASSERT_FALSE(odom.empty());
  const auto increments = bench->increments.all();
  double distance = 0.0, forward = 0.0;
  for (const auto& inc : increments) {
    distance += inc.distance;
    forward = std::max(forward, distance);
    EXPECT_NEAR(inc.dtheta, 0.0, 1e-12);
    EXPECT_GT(inc.covariance[0], 0.0);
    EXPECT_EQ(inc.header.frame_id, "base_link");
  }
  EXPECT_NEAR(forward, (truth[39] - truth[first]) / kCountsPerMetre, 0.01);
  EXPECT_NEAR(odom.back().pose.pose.position.x - odom.front().pose.pose.position.x,
              (truth[79] - truth[first + 1]) / kCountsPerMetre, 0.01);
  EXPECT_EQ(odom.back().header.frame_id, "odom");
  EXPECT_EQ(odom.back().child_frame_id, "base_link");
  EXPECT_NEAR(odom.back().twist.twist.linear.x, -v, 1e-3);
  const auto wheels = jointState(bench->joints.all(), "left_wheel_joint");
  ASSERT_TRUE(wheels);
  EXPECT_NEAR(wheels->velocity[0], -v / 0.10, 1e-2);
}

TEST(EmulatedDriver, CompassYawAppliesDeviationAndVariation) {
  // Test configuration: deviation +2 deg everywhere, variation 5 deg west (-5).
  // sensor 30 -> magnetic 32 -> true 27 -> ENU yaw 63 deg.
  const double stamp = now();
  bench->emulators->onCompass(em::CompassReading{stamp, 30.0});
  ASSERT_TRUE(waitFor([&] { return bench->imu.size() > 0; }));
  const sensor_msgs::Imu imu = bench->imu.all().back();
  EXPECT_EQ(imu.header.frame_id, "compass_link");
  EXPECT_NEAR(2.0 * std::atan2(imu.orientation.z, imu.orientation.w), 63.0 * kDeg, 1e-6);
  EXPECT_NEAR(imu.orientation_covariance[8], 0.0175 * 0.0175, 1e-12);
  EXPECT_EQ(imu.angular_velocity_covariance[0], -1.0);
  EXPECT_EQ(imu.linear_acceleration_covariance[0], -1.0);
  EXPECT_NEAR(imu.header.stamp.toSec(), stamp, 0.05);  // time of the sentence's arrival
  ASSERT_TRUE(waitFor([&] { return bench->headings.size() > 0; }));
  const auto h = bench->headings.all().back();
  EXPECT_EQ(h.sentence, "HDG");
  EXPECT_NEAR(h.sensor_heading_deg, 30.0, 1e-9);
  EXPECT_NEAR(h.magnetic_heading_deg, 32.0, 1e-9);
  EXPECT_NEAR(h.true_heading_deg, 27.0, 1e-9);
  EXPECT_NEAR(h.yaw, 63.0 * kDeg, 1e-9);
}

TEST(EmulatedDriver, BeltAndTurretRangesCarryTheirSensorGeometry) {
  const double stamp = now() - 0.2;
  bench->emulators->onSonar(em::SonarReading{stamp, 3, 1.5, true});
  bench->emulators->onSonar(em::SonarReading{stamp, 7, 0.0, false});
  em::TurretReading t;
  t.stamp = stamp + 0.1;
  t.turret = 1;
  t.angle = 90.0 * kDeg;
  t.ranges = {2.0, 2.1, 2.2};
  t.echo = {true, true, false};
  bench->emulators->onTurret(t);
  auto& belt3 = bench->ranges["sonar/belt_03"];
  auto& belt7 = bench->ranges["sonar/belt_07"];
  ASSERT_TRUE(waitFor([&] { return belt3.size() > 0 && belt7.size() > 0; }));
  const sensor_msgs::Range r = belt3.all().back();
  EXPECT_EQ(r.header.frame_id, "sonar_belt_03");
  EXPECT_EQ(r.radiation_type, sensor_msgs::Range::ULTRASOUND);
  EXPECT_FLOAT_EQ(r.field_of_view, 0.4363f);
  EXPECT_FLOAT_EQ(r.min_range, 0.30f);
  EXPECT_FLOAT_EQ(r.range, 1.5f);
  EXPECT_NEAR(r.header.stamp.toSec(), stamp, 0.03);
  const sensor_msgs::Range none = belt7.all().back();
  EXPECT_TRUE(std::isinf(none.range) && none.range > 0);  // REP-117: no echo

  auto& left = bench->ranges["sonar/turret_rear/rx_left"];
  auto& right = bench->ranges["sonar/turret_rear/rx_right"];
  ASSERT_TRUE(waitFor([&] { return left.size() > 0 && right.size() > 0; }));
  EXPECT_EQ(left.all().back().header.frame_id, "turret_rear_rx_left");
  EXPECT_FLOAT_EQ(left.all().back().range, 2.0f);
  EXPECT_TRUE(std::isinf(right.all().back().range));
  EXPECT_NEAR(left.all().back().header.stamp.toSec(), stamp + 0.1, 0.03);
  ASSERT_TRUE(
      waitFor([&] { return jointState(bench->joints.all(), "turret_rear_joint").has_value(); }));
  const auto joints = jointState(bench->joints.all(), "turret_rear_joint");
  ASSERT_EQ(joints->name[0], "turret_rear_joint");  // the echo's turret alone, at its stamp
  EXPECT_NEAR(joints->position[0], 90.0 * kDeg, 1e-9);
  EXPECT_NEAR(joints->header.stamp.toSec(), stamp + 0.1, 0.03);
}

TEST(EmulatedDriver, BeaconRangesAreStampedWithTheirMeasurementTime) {
  const double stamp = now() - 0.5;  // measured half a second before it is sent
  em::BeaconReading b;
  b.stamp = stamp;
  b.receiver = 1;
  b.emitter = 0;
  b.range = 7.25;
  b.valid = true;
  bench->emulators->onBeacon(b);
  ASSERT_TRUE(waitFor([&] { return bench->beacons.size() > 0; }));
  const auto m = bench->beacons.all().back();
  EXPECT_EQ(m.header.frame_id, "beacon_rx_right");
  EXPECT_EQ(m.receiver, 1);
  EXPECT_EQ(m.emitter, 0);
  EXPECT_NEAR(m.range, 7.25, 1e-9);
  EXPECT_NEAR(m.variance, 0.02 * 0.02, 1e-12);
  // The board clock is offset by 1234.5 s; the driver's estimate from the boards' prompt
  // IDENT answers maps it back to within milliseconds, although every beacon frame
  // arrives late (here by 0.5 s).
  EXPECT_NEAR(m.header.stamp.toSec(), stamp, 0.03);
}

TEST(EmulatedDriver, SonarServicesReachTheBoard) {
  ros::NodeHandle nh;
  ros::ServiceClient mode = nh.serviceClient<fusion_msgs::SetSonarMode>("sonar/set_mode");
  ros::ServiceClient turret = nh.serviceClient<fusion_msgs::TurretCommand>("sonar/turret_command");
  ASSERT_TRUE(mode.waitForExistence(ros::Duration(10)));
  ASSERT_TRUE(turret.waitForExistence(ros::Duration(10)));

  fusion_msgs::SetSonarMode set;
  set.request.pattern = fusion_msgs::SetSonarMode::Request::PATTERN_ALTERNATING;
  set.request.max_range = 3.0;
  ASSERT_TRUE(mode.call(set));
  EXPECT_TRUE(set.response.success) << set.response.message;
  {
    std::lock_guard<std::mutex> lock(bench->commands.mutex);
    ASSERT_FALSE(bench->commands.modes.empty());
    EXPECT_EQ(bench->commands.modes.back().first, em::SonarPattern::kAlternating);
    EXPECT_DOUBLE_EQ(bench->commands.modes.back().second, 3.0);
  }
  // The belt's Range messages now report the new maximum range.
  auto& belt3 = bench->ranges["sonar/belt_03"];
  belt3.clear();
  bench->emulators->onSonar(em::SonarReading{now(), 3, 4.0, true});
  ASSERT_TRUE(waitFor([&] { return belt3.size() > 0; }));
  EXPECT_FLOAT_EQ(belt3.all().back().max_range, 3.0f);
  EXPECT_TRUE(std::isinf(belt3.all().back().range));  // 4 m echo beyond the 3 m setting

  set.request.max_range = 9.0;  // beyond the hardware's 5 m
  ASSERT_TRUE(mode.call(set));
  EXPECT_FALSE(set.response.success);

  fusion_msgs::TurretCommand point;
  point.request.turret = fusion_msgs::TurretCommand::Request::TURRET_FRONT;
  point.request.command = fusion_msgs::TurretCommand::Request::COMMAND_POINT_TO;
  point.request.angle = 100.0 * kDeg;
  ASSERT_TRUE(turret.call(point));
  EXPECT_TRUE(point.response.success) << point.response.message;
  EXPECT_NEAR(point.response.angle, 99.0 * kDeg, 1e-9);  // nearest 3-degree step
  fusion_msgs::TurretCommand reset;
  reset.request.turret = fusion_msgs::TurretCommand::Request::TURRET_REAR;
  reset.request.command = fusion_msgs::TurretCommand::Request::COMMAND_RESET;
  ASSERT_TRUE(turret.call(reset));
  EXPECT_TRUE(reset.response.success) << reset.response.message;
  std::lock_guard<std::mutex> lock(bench->commands.mutex);
  ASSERT_EQ(bench->commands.points.size(), 1u);
  EXPECT_EQ(bench->commands.points[0].first, 0);
  EXPECT_NEAR(bench->commands.points[0].second, 99.0 * kDeg, 1e-9);
  ASSERT_EQ(bench->commands.resets.size(), 1u);
  EXPECT_EQ(bench->commands.resets[0], 1);
}

TEST(EmulatedDriver, CmdVelBecomesWheelSpeedsThenTimesOut) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  ASSERT_TRUE(waitFor([&] { return pub.getNumSubscribers() > 0; }));
  geometry_msgs::Twist twist;
  twist.linear.x = 0.4;
  twist.angular.z = 0.8;  // track 0.5 m: wheels 0.4 -+ 0.2
  const auto seen = [&](double l, double r) {
    std::lock_guard<std::mutex> lock(bench->commands.mutex);
    return !bench->commands.speeds.empty() &&
           std::fabs(bench->commands.speeds.back().first - l) < 1e-3 &&
           std::fabs(bench->commands.speeds.back().second - r) < 1e-3;
  };
  EXPECT_TRUE(waitFor([&] {
    pub.publish(twist);
    return seen(0.2, 0.6);
  }));
  // No more cmd_vel: after the 0.5 s timeout the wheels are stopped.
  EXPECT_TRUE(waitFor([&] { return seen(0.0, 0.0); }, 3.0));
}

TEST(EmulatedDriver, CorruptedInputIsCountedOnDiagnosticsWithItsReason) {
  // Encoder board: a frame with a flipped payload bit.
  auto bad =
      p::encodeFrame(p::BoardId::kMotor, p::msg::kWheelSample, 0, p::encode(p::WheelSample{}));
  bad[10] ^= 0x01;
  bench->emulators->injectBytes(em::Board::kEncoders, bad);
  // Sonar board: a beacon board's frame on the sonar line (swapped cables).
  bench->emulators->injectBytes(
      em::Board::kSonar,
      p::encodeFrame(p::BoardId::kBeacon, p::msg::kBeaconRange, 0, p::encode(p::BeaconRange{})));
  // Compass: two sentences with bad checksums, one from a GPS, one truncated.
  bench->emulators->injectBytes(em::Board::kCompass,
                                std::string("$HCHDM,238.5,M*29\r\n$HCHDG,98.3,0.0,E,12.6,W*58\r\n"
                                            "$GPHDT,274.07,T*03\r\n$HCHDM,17"));
  bench->emulators->onCompass(em::CompassReading{now(), 10.0});
  // Beacon board: an emitter the world's beacons.yaml does not have.
  em::BeaconReading b;
  b.stamp = now();
  b.emitter = 5;
  b.range = 1.0;
  b.valid = true;
  bench->emulators->onBeacon(b);

  EXPECT_TRUE(waitFor([&] { return bench->diagnosticCount("encoders", "rejected: bad CRC") == 1; }))
      << bench->diagnostic("encoders", "rejected");
  EXPECT_TRUE(waitFor([&] {
    return bench->diagnosticCount("sonar", "rejected: frame from another board (id 3)") == 1;
  }));
  EXPECT_TRUE(waitFor([&] {
    return bench->diagnosticCount("compass", "rejected: bad checksum") == 2 &&
           bench->diagnosticCount("compass", "rejected: truncated sentence") == 1 &&
           bench->diagnosticCount("compass", "ignored: talker GP") == 1;
  })) << "compass rejected "
      << bench->diagnostic("compass", "rejected");
  EXPECT_TRUE(waitFor([&] {
    return bench->diagnosticCount(
               "beacons", "rejected: BEACON_RANGE: emitter 5 is not in the beacon map") == 1;
  }));
  // The compass went on working after the bad lines.
  EXPECT_TRUE(waitFor([&] {
    const auto h = bench->headings.all();
    return !h.empty() && std::fabs(h.back().sensor_heading_deg - 10.0) < 1e-9;
  }));
}

// ---- test/robot_driver_board_subset.test: encoder and compass boards only ----

TEST(BoardSubset, AbsentBoardsAreReportedAndTheOthersWork) {
  using diagnostic_msgs::DiagnosticStatus;
  for (const char* device : {"encoders", "compass"}) {
    EXPECT_TRUE(waitFor([&] { return bench->diagnostic(device, "connected") == "True"; }, 20.0))
        << device << " never connected";
  }
  // Not configured (sonar/enabled: false): said so, not an error.
  ASSERT_TRUE(waitFor([&] { return !bench->status("sonar").message.empty(); }));
  EXPECT_EQ(bench->status("sonar").level, DiagnosticStatus::OK);
  EXPECT_EQ(bench->status("sonar").message, "not configured (sonar/enabled: false)");
  // Configured, but its device is missing: an error on /diagnostics, the driver goes on.
  ASSERT_TRUE(waitFor([&] { return !bench->status("beacons").message.empty(); }));
  EXPECT_EQ(bench->status("beacons").level, DiagnosticStatus::ERROR);
  EXPECT_NE(bench->status("beacons").message.find("not connected"), std::string::npos)
      << bench->status("beacons").message;
  // No topic for the absent sonar; its services say why they cannot work.
  ros::master::V_TopicInfo topics;
  ASSERT_TRUE(ros::master::getTopics(topics));
  for (const auto& t : topics) EXPECT_EQ(t.name.find("/sonar/"), std::string::npos) << t.name;
  ros::NodeHandle nh;
  ros::ServiceClient mode = nh.serviceClient<fusion_msgs::SetSonarMode>("sonar/set_mode");
  ASSERT_TRUE(mode.waitForExistence(ros::Duration(10)));
  fusion_msgs::SetSonarMode set;
  set.request.pattern = fusion_msgs::SetSonarMode::Request::PATTERN_CIRCULAR;
  set.request.max_range = 3.0;
  ASSERT_TRUE(mode.call(set));
  EXPECT_FALSE(set.response.success);
  EXPECT_NE(set.response.message.find("no sonar board"), std::string::npos);

  ros::WallDuration(0.3).sleep();  // past the driver's discard of stale bytes at connection
  bench->emulators->onCompass(em::CompassReading{now(), 30.0});
  EXPECT_TRUE(waitFor([&] { return bench->imu.size() > 0; }));
  em::WheelReading w;
  for (int i = 0; i < 3; ++i) {
    w.stamp = now();
    w.left_count = w.right_count = static_cast<uint16_t>(100 + 10 * i);
    w.left_speed = w.right_speed = 0.2;
    bench->emulators->onWheels(w);
    ros::WallDuration(0.05).sleep();
  }
  EXPECT_TRUE(waitFor([&] { return bench->increments.size() >= 2; }));
}

TEST(BoardSubset, AReconnectedEncoderLinkResetsTheCounters) {
  // Drives, then the link drops (the emulators close their ptys) and comes back with the
  // board's counters elsewhere (it restarted): no glitch, no motion across the outage.
  const auto drive = [](int64_t from, int readings) {
    for (int i = 0; i < readings; ++i) {
      em::WheelReading w;
      w.stamp = now();
      w.left_count = w.right_count = static_cast<uint16_t>(from + 10 * i);
      w.left_speed = w.right_speed = 10.0 * 20.0 / kCountsPerMetre;
      bench->emulators->onWheels(w);
      ros::WallDuration(0.05).sleep();
    }
  };
  ASSERT_TRUE(waitFor([&] { return bench->diagnostic("encoders", "connected") == "True"; }, 20.0));
  ros::WallDuration(0.3).sleep();
  drive(1000, 5);
  ASSERT_TRUE(waitFor([&] {
    const auto t = bench->ticks.all();
    return !t.empty() && t.back().left_raw == 1040;
  }));
  const int64_t before = bench->ticks.all().back().left;
  const uint64_t resets = bench->diagnosticCount("encoders", "counter resets (link reconnected)");
  const uint32_t glitches = bench->ticks.all().back().glitches;

  bench->stopEmulators();
  EXPECT_TRUE(waitFor([&] { return bench->diagnostic("encoders", "connected") == "False"; }));
  bench->startEmulators();
  EXPECT_TRUE(waitFor([&] { return bench->diagnostic("encoders", "connected") == "True"; }));
  ros::WallDuration(0.3).sleep();
  bench->increments.clear();
  drive(40000, 4);
  ASSERT_TRUE(waitFor([&] {
    const auto t = bench->ticks.all();
    return !t.empty() && t.back().left_raw == 40030;
  }));
  const auto after = bench->ticks.all().back();
  EXPECT_EQ(after.glitches, glitches);
  // The first reading after the reconnection is the new reference: 30 counts since it.
  EXPECT_EQ(after.left - before, 30);
  for (const auto& inc : bench->increments.all()) EXPECT_LT(std::fabs(inc.distance), 0.01);
  EXPECT_TRUE(waitFor([&] {
    return bench->diagnosticCount("encoders", "counter resets (link reconnected)") == resets + 1;
  }));
}

TEST(BoardSubset, AWrongTypedParameterStopsTheNodeNamingIt) {
  // A second driver node with the first one's parameters, one of them a word for a number.
  XmlRpc::XmlRpcValue params;
  ASSERT_TRUE(ros::param::get("/robot_driver", params));
  params["encoders"]["speed_margin"] = std::string("fast");
  ros::param::set("/bad_driver", params);
  FILE* out = ::popen("rosrun robot_driver robot_driver_node __name:=bad_driver 2>&1", "r");
  ASSERT_NE(out, nullptr);
  std::string text;
  char buffer[512];
  while (std::fgets(buffer, sizeof(buffer), out)) text += buffer;
  const int status = ::pclose(out);
  ASSERT_TRUE(WIFEXITED(status)) << text;
  EXPECT_EQ(WEXITSTATUS(status), 1) << text;
  EXPECT_NE(text.find("/bad_driver/encoders/speed_margin has the wrong type (expected a number)"),
            std::string::npos)
      << text;
  ros::param::del("/bad_driver");
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "emulated_driver_test");
  ros::NodeHandle nh, pnh("~");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  Bench b;
  bench = &b;
  const std::string port_dir = pnh.param<std::string>("port_dir", "/tmp/robot_driver_emulated");
  const auto boards = pnh.param<std::vector<std::string>>(
      "boards", std::vector<std::string>{"encoders", "compass", "sonar", "beacons"});
  b.start(nh, port_dir, boards);
  const int result = RUN_ALL_TESTS();
  b.stop();  // removes the links
  ::rmdir(port_dir.c_str());
  return result;
}
