#include "fusion_nodes/state/param_source.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "fusion_nodes/state/logical_sensor.h"

namespace fusion_nodes {
namespace {

const char* const kNodes = R"(
defaults: &defaults
  layout: velocity
  initial_pose: [1.0, 2, 0.5]
  process_noise: {x: 1.0e-5, v: 0.25}
  sensor: {type: fusion_nodes/ImuSensor, expected_period: 0.01}
imu:
  <<: *defaults
  layout: thesis_shared
  name_as_number: 3
  quoted: "0.5"
  flag: true
  bad_list: [1.0, a]
  sensor:
    type: fusion_nodes/OdometryTwistSensor
    topic: odometry/wheel
)";

TEST(YamlParamSource, ReadsOwnKeysBeforeMergedOnes) {
  const YAML::Node root = YAML::Load(kNodes);
  const YamlParamSource p(root["imu"], "/fusion/imu");
  EXPECT_EQ(p.param("layout", "none"), "thesis_shared");
  // From the merged defaults.
  EXPECT_EQ(numberListParam(p, "initial_pose", 3, true, {}), (std::vector<double>{1.0, 2.0, 0.5}));
  const auto noise = p.numberMap("process_noise");
  ASSERT_EQ(noise.size(), 2u);
  EXPECT_EQ(noise[1].first, "v");
  EXPECT_DOUBLE_EQ(*noise[1].second, 0.25);
  // The merge is shallow, as rosparam's: the node's own sensor map replaces the defaults'.
  EXPECT_EQ(p.child("sensor")->param("type", ""), "fusion_nodes/OdometryTwistSensor");
  EXPECT_FALSE(p.child("sensor")->has("expected_period"));
  EXPECT_EQ(p.param("missing", "fallback"), "fallback");
}

TEST(YamlParamSource, TypesAsTheParameterServer) {
  const YAML::Node root = YAML::Load(kNodes);
  const YamlParamSource p(root["imu"], "/fusion/imu");
  std::string s;
  EXPECT_FALSE(p.get("name_as_number", &s));  // a number is not a string
  EXPECT_TRUE(p.get("quoted", &s));           // a quoted number is
  EXPECT_EQ(s, "0.5");
  double d = 0.0;
  EXPECT_FALSE(p.get("quoted", &d));
  EXPECT_TRUE(p.get("name_as_number", &d));
  EXPECT_DOUBLE_EQ(d, 3.0);
  EXPECT_TRUE(p.param("flag", false));
  EXPECT_EQ(p.shape("initial_pose"), ParamSource::Shape::kList);
  EXPECT_EQ(p.shape("process_noise"), ParamSource::Shape::kMap);
}

TEST(YamlParamSource, StrictListChecksNameTheParameter) {
  const YAML::Node root = YAML::Load(kNodes);
  const YamlParamSource p(root["imu"], "/fusion/imu");
  try {
    numberListParam(p, "bad_list", 0, true, {});
    FAIL() << "a list with a string was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/fusion/imu/bad_list"), std::string::npos) << e.what();
  }
  EXPECT_THROW(numberListParam(p, "initial_pose", 2, true, {}), std::runtime_error);
  EXPECT_THROW(numberListParam(p, "layout", 0, true, {}), std::runtime_error);
  EXPECT_THROW(numberListParam(p, "absent", 0, true, {}), std::runtime_error);
  EXPECT_THROW(requiredParam(p, "absent"), std::runtime_error);
}

TEST(YamlParamSource, SetCopiesAMergedMapInsteadOfChangingIt) {
  YAML::Node root = YAML::Load(kNodes);
  YAML::Node other = YAML::Load("a: &d {sensor: {type: T, topic: x}}\nb: {<<: *d}\nc: {<<: *d}\n");
  YamlParamSource::set(other["b"], "sensor/topic", YAML::Node("y"));
  EXPECT_EQ(YamlParamSource(other["b"], "b").child("sensor")->param("topic", ""), "y");
  EXPECT_EQ(YamlParamSource(other["b"], "b").child("sensor")->param("type", ""), "T");
  EXPECT_EQ(YamlParamSource(other["c"], "c").child("sensor")->param("topic", ""), "x");
  YamlParamSource::set(root["imu"], "filter_config", YAML::Node("/tmp/f.yaml"));
  EXPECT_EQ(YamlParamSource(root["imu"], "imu").param("filter_config", ""), "/tmp/f.yaml");
  EXPECT_THROW(YamlParamSource::set(root["imu"], "layout/x", YAML::Node(1)), std::runtime_error);
}

}  // namespace
}  // namespace fusion_nodes
