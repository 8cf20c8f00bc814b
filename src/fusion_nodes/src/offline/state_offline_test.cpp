// The offline tool on synthetic bags of a generic robot (synthetic_bag.h) with the generic
// robot's configuration (config/generic_robot_nodes.yaml): deterministic output, and a fused
// track close to the known trajectory.
#include "state_offline.h"

#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "synthetic_bag.h"

namespace fusion_nodes {
namespace {

const std::string kConfig = std::string(FUSION_NODES_SOURCE_DIR) + "/config/";

std::string tmpPath(const std::string& name) {
  return "/tmp/fusion_offline_test_" + std::to_string(getpid()) + "_" + name;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Row {
  double t, x, y, yaw, var_x, var_y, var_yaw;
  std::string node;
};

std::vector<Row> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,x,y,yaw,var_x,var_y,var_yaw,node");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    Row r;
    char node[64] = {};
    EXPECT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%63s", &r.t, &r.x, &r.y,
                          &r.yaw, &r.var_x, &r.var_y, &r.var_yaw, node),
              8)
        << line;
    r.node = node;
    rows.push_back(r);
  }
  return rows;
}

OfflineOptions genericOptions(const std::string& bag, const std::string& out) {
  OfflineOptions o;
  o.config = kConfig + "generic_robot_nodes.yaml";
  o.filter_config = kConfig + "state_filter.yaml";
  o.selector_config = kConfig + "best_estimate_selector.yaml";
  o.input = bag;
  o.output_bag = out + ".bag";
  o.output_csv = out + ".csv";
  return o;
}

// The largest position and yaw error of the CSV's rows against the truth.
void trackErrors(const std::vector<Row>& rows, const SyntheticTrajectory& truth, double* position,
                 double* yaw) {
  *position = *yaw = 0.0;
  for (const Row& r : rows) {
    const TruthPose p = truth.at(r.t);
    *position = std::max(*position, std::hypot(r.x - p.x, r.y - p.y));
    *yaw = std::max(*yaw, std::abs(std::remainder(r.yaw - p.yaw, 2.0 * M_PI)));
  }
}

class StateOfflineTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { ros::Time::init(); }
  void TearDown() override {
    for (const auto& f : files_) std::remove(f.c_str());
  }
  std::string file(const std::string& name) {
    files_.push_back(tmpPath(name));
    return files_.back();
  }
  std::vector<std::string> files_;
};

TEST_F(StateOfflineTest, SameBagTwiceGivesIdenticalOutput) {
  SyntheticBagSpec spec;
  spec.duration = 20.0;
  spec.gnss_rate = 5.0;
  const SyntheticTrajectory truth(spec);
  const std::string bag = file("in.bag");
  const std::uint64_t written = writeSyntheticBag(bag, spec, truth);
  const std::string a = file("a"), b = file("b");
  files_.insert(files_.end(), {a + ".bag", a + ".csv", b + ".bag", b + ".csv"});
  const OfflineStats sa = runOfflineFusion(genericOptions(bag, a));
  const OfflineStats sb = runOfflineFusion(genericOptions(bag, b));
  EXPECT_EQ(sa.messages, written);
  // Every message but /tf_static reached its node; the three nodes cycled every 0.05 s.
  EXPECT_EQ(sa.sensor_messages, written - 1);
  EXPECT_EQ(sa.type_mismatches, 0u);
  EXPECT_NEAR(static_cast<double>(sa.cycles), 3 * 20.0 / 0.05, 3.0);
  EXPECT_GT(sa.contributions, 0u);
  EXPECT_GT(sa.outputs, 300u);  // 20 Hz over 20 s
  const std::string csv_a = readFile(a + ".csv");
  EXPECT_GT(csv_a.size(), 1000u);
  EXPECT_EQ(csv_a, readFile(b + ".csv"));
  EXPECT_EQ(readFile(a + ".bag"), readFile(b + ".bag"));
  EXPECT_EQ(sa.outputs, sb.outputs);

  // The output bag: the selector's choice on fusion/pose and fusion/odometry, every node's
  // estimate on fusion/estimates.
  rosbag::Bag out(a + ".bag");
  rosbag::View poses(out, rosbag::TopicQuery(std::vector<std::string>{"/fusion/pose"}));
  rosbag::View odometry(out, rosbag::TopicQuery(std::vector<std::string>{"/fusion/odometry"}));
  rosbag::View estimates(out, rosbag::TopicQuery(std::vector<std::string>{"/fusion/estimates"}));
  EXPECT_EQ(poses.size(), sa.outputs);
  EXPECT_EQ(odometry.size(), sa.outputs);
  EXPECT_EQ(estimates.size(), sa.estimates);
  EXPECT_NEAR(static_cast<double>(sa.estimates), static_cast<double>(sa.cycles), 0.0);
}

TEST_F(StateOfflineTest, FusedTrackFollowsTheKnownTrajectory) {
  SyntheticBagSpec spec;
  spec.duration = 60.0;
  spec.gnss_rate = 5.0;
  // Wheels 3 % too large and a yaw-rate bias: odometry alone drifts, the gyro keeps the
  // heading and the fixes the position.
  spec.speed_scale = 1.03;
  spec.yaw_rate_bias = 0.02;
  const SyntheticTrajectory truth(spec);
  const std::string bag = file("truth.bag");
  writeSyntheticBag(bag, spec, truth);

  // Odometry twist and the rotated IMU's yaw rate only: dead reckoning.
  const std::string dr = file("dr");
  files_.insert(files_.end(), {dr + ".bag", dr + ".csv"});
  auto o = genericOptions(bag, dr);
  o.nodes = {"wheel_odometry", "imu"};
  runOfflineFusion(o);
  double dr_position = 0.0, dr_yaw = 0.0;
  const auto dr_rows = readCsv(dr + ".csv");
  ASSERT_GT(dr_rows.size(), 1000u);
  trackErrors(dr_rows, truth, &dr_position, &dr_yaw);

  // With the GNSS fixes (0.3 m per axis).
  const std::string all = file("all");
  files_.insert(files_.end(), {all + ".bag", all + ".csv"});
  runOfflineFusion(genericOptions(bag, all));
  double all_position = 0.0, all_yaw = 0.0;
  const auto rows = readCsv(all + ".csv");
  trackErrors(rows, truth, &all_position, &all_yaw);
  const TruthPose end = truth.at(rows.back().t);
  const double final_error = std::hypot(rows.back().x - end.x, rows.back().y - end.y);
  std::printf(
      "dead reckoning: max %.3f m, %.4f rad; with GNSS: max %.3f m, %.4f rad, "
      "final %.3f m\n",
      dr_position, dr_yaw, all_position, all_yaw, final_error);
  // Bounds about 1.5-2 times the errors measured on this bag (dead reckoning: max 0.40 m,
  // 0.006 rad; with GNSS: max 0.17 m, 0.038 rad, final 0.15 m).
  EXPECT_LT(dr_position, 0.6);
  EXPECT_LT(dr_yaw, 0.012);
  EXPECT_LT(all_position, 0.3);
  EXPECT_LT(all_yaw, 0.07);
  EXPECT_LT(final_error, 0.3);
  EXPECT_LT(all_position, 0.6 * dr_position);  // the fixes bound the odometry's drift
}

TEST_F(StateOfflineTest, BadConfigurationIsAClearError) {
  SyntheticBagSpec spec;
  spec.duration = 1.0;
  const SyntheticTrajectory truth(spec);
  const std::string bag = file("bad.bag");
  writeSyntheticBag(bag, spec, truth);
  auto o = genericOptions(bag, file("bad"));
  o.output_bag.clear();
  o.output_csv.clear();
  o.nodes = {"no_such_node"};
  EXPECT_THROW(runOfflineFusion(o), std::runtime_error);
  o.nodes = {"imu"};
  o.settings = {{"imu/layout", "unicycle_of_doom"}};
  try {
    runOfflineFusion(o);
    FAIL() << "a bad layout was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/fusion/imu/layout"), std::string::npos) << e.what();
  }
  o.settings = {};
  o.input = file("missing.bag");
  EXPECT_THROW(runOfflineFusion(o), std::runtime_error);
}

}  // namespace
}  // namespace fusion_nodes
