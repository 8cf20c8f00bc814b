#include "robot_sim/faults/fault_schedule.h"

#include <gtest/gtest.h>

#include <fstream>

namespace robot_sim {
namespace {

FaultSchedule example() {
  return FaultSchedule({{"compass", FaultType::kBias, 10, 20, 0.1, LinkDirection::kBoth},
                        {"compass", FaultType::kNoisy, 15, 25, 0.3, LinkDirection::kBoth},
                        {"compass", FaultType::kNoisy, 15, 25, 0.4, LinkDirection::kBoth},
                        {"sonar_belt", FaultType::kSilent, 5, 6, 0.0, LinkDirection::kBoth},
                        {"sonar_belt_03", FaultType::kStuck, 30, 40, 0.0, LinkDirection::kBoth},
                        {"beacons", FaultType::kLinkCut, 50, 60, 0.0, LinkDirection::kIncoming}});
}

TEST(FaultSchedule, EffectsCombineOverTheirIntervals) {
  const FaultSchedule s = example();
  EXPECT_DOUBLE_EQ(s.effect({"compass"}, 9.99).bias, 0.0);
  EXPECT_DOUBLE_EQ(s.effect({"compass"}, 10.0).bias, 0.1);          // start is inclusive
  EXPECT_DOUBLE_EQ(s.effect({"compass"}, 20.0).bias, 0.0);          // end is exclusive
  EXPECT_NEAR(s.effect({"compass"}, 16).noise_stddev, 0.5, 1e-12);  // in quadrature
  EXPECT_TRUE(s.effect({"sonar_belt_00", "sonar_belt"}, 5.5).silent);
  EXPECT_FALSE(s.effect({"sonar_belt_00", "sonar_belt"}, 35).stuck);
  EXPECT_TRUE(s.effect({"sonar_belt_03", "sonar_belt"}, 35).stuck);
  EXPECT_FALSE(s.effect({"beacons"}, 55).silent);  // a link cut is not a sensor fault
}

TEST(FaultSchedule, LinkStatesAndTransitions) {
  const FaultSchedule s = example();
  const auto links = s.links({"beacons", "compass"}, 55);
  ASSERT_EQ(links.size(), 2u);
  EXPECT_FALSE(links[0].incoming_up);
  EXPECT_TRUE(links[0].outgoing_up);
  EXPECT_TRUE(links[1].incoming_up);
  EXPECT_TRUE(s.links({"beacons"}, 60)[0].incoming_up);
  const std::vector<double> expected{5, 6, 10, 15, 20, 25, 30, 40, 50, 60};
  EXPECT_EQ(s.transitions(), expected);
  EXPECT_EQ(s.activeAt(16).size(), 3u);
}

TEST(FaultSchedule, ValidatesNamesAndValues) {
  const FaultSchedule s = example();
  EXPECT_NO_THROW(s.validate({"compass", "sonar_belt", "sonar_belt_03"}, {"beacons"}));
  EXPECT_THROW(s.validate({"compass", "sonar_belt"}, {"beacons"}), std::invalid_argument);
  EXPECT_THROW(s.validate({"compass", "sonar_belt", "sonar_belt_03"}, {}), std::invalid_argument);
  EXPECT_THROW(FaultSchedule({{"compass", FaultType::kBias, 10, 10, 0.1}}), std::invalid_argument);
  EXPECT_THROW(FaultSchedule({{"compass", FaultType::kNoisy, 1, 2, -0.1}}), std::invalid_argument);
  EXPECT_THROW(FaultSchedule({{"", FaultType::kSilent, 1, 2, 0}}), std::invalid_argument);
}

TEST(FaultSchedule, LoadsYaml) {
  const std::string path = "/tmp/robot_sim_faults_test.yaml";
  std::ofstream(path)
      << "faults:\n"
         "  - {sensor: compass, type: bias, start: 1, end: 2, value: 0.2}\n"
         "  - {sensor: beacons, type: link_cut, start: 3, end: 4, direction: outgoing}\n";
  const FaultSchedule s = FaultSchedule::load(path);
  ASSERT_EQ(s.faults().size(), 2u);
  EXPECT_EQ(s.faults()[0].type, FaultType::kBias);
  EXPECT_EQ(s.faults()[1].direction, LinkDirection::kOutgoing);
  std::ofstream(path) << "faults:\n  - {sensor: compass, type: melted, start: 1, end: 2}\n";
  EXPECT_THROW(FaultSchedule::load(path), std::runtime_error);
  std::ofstream(path) << "faults:\n  - {sensor: compass, type: bias, start: 1, end: 2}\n";
  EXPECT_THROW(FaultSchedule::load(path), std::runtime_error);  // a bias needs a value
  std::ofstream(path) << "faults:\n  - {sensor: compass, type: silent, start: 3, end: 2}\n";
  EXPECT_THROW(FaultSchedule::load(path), std::runtime_error);
  std::remove(path.c_str());
}

TEST(StuckValue, HoldsTheLastGoodValue) {
  StuckValue<int> v;
  EXPECT_EQ(v.apply(false, 1), 1);
  EXPECT_EQ(v.apply(false, 2), 2);
  EXPECT_EQ(v.apply(true, 3), 2);
  EXPECT_EQ(v.apply(true, 4), 2);
  EXPECT_EQ(v.apply(false, 5), 5);
}

}  // namespace
}  // namespace robot_sim
