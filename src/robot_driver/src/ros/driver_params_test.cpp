// The driver's parameter reading, without a ROS master: the tree the parameter server would
// return for ~, built from the package's config/driver.yaml and config/compass.yaml.
#include "driver_params.h"

#include <gtest/gtest.h>

namespace robot_driver {
namespace ros_adapter {
namespace {

const std::string kPackage = ROBOT_DRIVER_SOURCE_DIR;
const std::string kNs = "/robot_driver";

// driver.yaml with what launch/driver.launch adds: files, ports, the compass calibration.
YAML::Node launchTree() {
  YAML::Node tree = YAML::LoadFile(kPackage + "/config/driver.yaml");
  tree["robot_file"] = kPackage + "/config/robot.yaml";
  tree["beacons_file"] = kPackage + "/config/beacons.yaml";
  const YAML::Node compass = YAML::LoadFile(kPackage + "/config/compass.yaml");
  for (const auto& kv : compass) tree["compass"][kv.first.as<std::string>()] = kv.second;
  return tree;
}

std::string errorOf(const YAML::Node& tree) {
  try {
    readDriverParams(tree, kNs, nullptr);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

TEST(DriverParams, ReadsThePackageConfigurationWithoutWarnings) {
  std::vector<std::string> warnings;
  const DriverParams d = readDriverParams(launchTree(), kNs, &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  EXPECT_EQ(d.encoder_port.device, "/dev/robot/encoders");
  EXPECT_EQ(d.compass_port.baud, 4800u);
  EXPECT_DOUBLE_EQ(d.encoders.limits.speed_margin, 1.5);
  EXPECT_EQ(d.encoders.limits.resync_after, 3);
  EXPECT_TRUE(d.boards.encoders && d.boards.compass && d.boards.sonar && d.boards.beacons);
  EXPECT_EQ(d.beacons_board.emitters, 2u);
}

TEST(DriverParams, AWrongTypeIsAnErrorNamingTheKey) {
  struct Case {
    const char* section;  // "" for the top level
    const char* key;
    YAML::Node value;
    const char* expected;
  };
  const std::vector<Case> cases = {
      {"encoders", "speed_margin", YAML::Node("fast"),
       "/robot_driver/encoders/speed_margin has the wrong type (expected a number)"},
      {"encoders", "resync_after", YAML::Node(2.5),
       "/robot_driver/encoders/resync_after has the wrong type (expected an integer)"},
      {"", "publish_odom_tf", YAML::Node(1),
       "/robot_driver/publish_odom_tf has the wrong type (expected true or false)"},
      {"compass", "talkers", YAML::Node("HC"), "/robot_driver/compass/talkers has the wrong type"},
      {"sonar", "enabled", YAML::Node("no sonar"),
       "/robot_driver/sonar/enabled has the wrong type (expected true or false)"},
      {"", "odom_frame", YAML::Load("[odom]"),
       "/robot_driver/odom_frame has the wrong type (expected a string)"},
      {"", "encoders", YAML::Node(3), "/robot_driver/encoders must be a map of parameters"},
  };
  for (const auto& c : cases) {
    YAML::Node tree = launchTree();
    if (std::string(c.section).empty()) {
      tree[c.key] = c.value;
    } else {
      tree[c.section][c.key] = c.value;
    }
    EXPECT_NE(errorOf(tree).find(c.expected), std::string::npos) << c.key << ": " << errorOf(tree);
  }
}

TEST(DriverParams, BadValuesNameTheKey) {
  YAML::Node tree = launchTree();
  tree["encoders"]["dynamo_tolerance"] = -0.3;
  EXPECT_EQ(errorOf(tree), "/robot_driver/encoders/dynamo_tolerance must be a positive number");
  tree = launchTree();
  tree["compass"]["deviation_table"] = YAML::Load("[[0, 2], [90]]");
  EXPECT_EQ(errorOf(tree),
            "/robot_driver/compass/deviation_table entry 1 must be [sensor_heading_deg, "
            "deviation_deg]");
  tree = launchTree();
  tree["sonar"]["port"] = "";
  EXPECT_EQ(errorOf(tree), "/robot_driver/sonar/port is required");
  tree = launchTree();
  tree["robot_file"] = "/nonexistent/robot.yaml";
  EXPECT_NE(errorOf(tree).find("/nonexistent/robot.yaml"), std::string::npos);
}

TEST(DriverParams, UnknownKeysAreWarningsNamingThem) {
  YAML::Node tree = launchTree();
  tree["encoders"]["speed_marign"] = 2.0;  // misspelt: speed_margin keeps its default
  tree["odom_farme"] = "odom";
  tree["sonar"]["extra"]["depth"] = 1;
  std::vector<std::string> warnings;
  const DriverParams d = readDriverParams(tree, kNs, &warnings);
  EXPECT_DOUBLE_EQ(d.encoders.limits.speed_margin, 1.5);
  ASSERT_EQ(warnings.size(), 3u);
  std::string all;
  for (const auto& w : warnings) all += w + "\n";
  EXPECT_NE(all.find("unknown parameter /robot_driver/encoders/speed_marign"), std::string::npos)
      << all;
  EXPECT_NE(all.find("/robot_driver/odom_farme"), std::string::npos) << all;
  EXPECT_NE(all.find("/robot_driver/sonar/extra/depth"), std::string::npos) << all;
}

TEST(DriverParams, ABoardCanBeAbsent) {
  YAML::Node tree = launchTree();
  tree["sonar"]["enabled"] = false;
  tree["sonar"].remove("port");
  tree["beacons"]["enabled"] = false;
  tree["beacons"].remove("port");
  tree.remove("beacons_file");  // no beacon board, no beacon map
  std::vector<std::string> warnings;
  const DriverParams d = readDriverParams(tree, kNs, &warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_TRUE(d.boards.encoders);
  EXPECT_TRUE(d.boards.compass);
  EXPECT_FALSE(d.boards.sonar);
  EXPECT_FALSE(d.boards.beacons);
  EXPECT_TRUE(d.sonar_port.device.empty());
  EXPECT_TRUE(d.beacons.emitters.empty());
  // An enabled board still needs its port.
  tree["beacons"]["enabled"] = true;
  tree["beacons_file"] = kPackage + "/config/beacons.yaml";
  EXPECT_EQ(errorOf(tree), "/robot_driver/beacons/port is required");
}

TEST(DriverParams, TheParameterServerTreeKeepsItsTypes) {
  XmlRpc::XmlRpcValue tree;
  tree["flag"] = true;
  tree["count"] = 3;
  tree["margin"] = 1.5;
  tree["name"] = std::string("odom");
  tree["list"][0] = 1;
  tree["list"][1] = 2.5;
  tree["nested"]["port"] = std::string("/dev/x");
  const YAML::Node y = toYaml(tree);
  EXPECT_TRUE(y["flag"].as<bool>());
  EXPECT_EQ(y["count"].as<int>(), 3);
  EXPECT_THROW(y["margin"].as<int>(), YAML::Exception);  // a double stays a double
  EXPECT_DOUBLE_EQ(y["margin"].as<double>(), 1.5);
  EXPECT_THROW(y["count"].as<bool>(), YAML::Exception);  // an integer is not a flag
  EXPECT_EQ(y["name"].as<std::string>(), "odom");
  ASSERT_TRUE(y["list"].IsSequence());
  EXPECT_DOUBLE_EQ(y["list"][1].as<double>(), 2.5);
  EXPECT_EQ(y["nested"]["port"].as<std::string>(), "/dev/x");
}

}  // namespace
}  // namespace ros_adapter
}  // namespace robot_driver
