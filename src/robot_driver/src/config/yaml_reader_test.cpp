#include "robot_driver/config/yaml_reader.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace robot_driver {
namespace config {
namespace {

// The message of the error `f` throws; fails the test if it throws none.
template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

const char* kText =
    "wheels: {radius: 0.1, count: 3, name: left, enabled: true, empty: ~, list: [1, 2]}\n"
    "units:\n  - {name: a, x: 1}\n  - {name: b, x: .nan}\n";

TEST(YamlReader, ReadsTypedValuesAndDefaults) {
  const YamlReader r = YamlReader::parse(kText, "test");
  const YamlReader w = r.child("wheels");
  EXPECT_DOUBLE_EQ(w.positive("radius"), 0.1);
  EXPECT_EQ(w.get<int>("count"), 3);
  EXPECT_DOUBLE_EQ(w.get<double>("count"), 3.0);  // an integer is a number
  EXPECT_EQ(w.get<std::string>("name"), "left");
  EXPECT_TRUE(w.get<bool>("enabled"));
  EXPECT_EQ(w.get<std::vector<int>>("list"), (std::vector<int>{1, 2}));
  EXPECT_DOUBLE_EQ(w.get<double>("track", 0.5), 0.5);
  EXPECT_DOUBLE_EQ(w.positive("track", 0.5), 0.5);
  EXPECT_DOUBLE_EQ(w.number("radius", 0.0, 1.0), 0.1);
  EXPECT_TRUE(r.childOrEmpty("absent").unknownKeys({}).empty());
  EXPECT_TRUE(w.childOrEmpty("empty").node().IsMap());
  ASSERT_EQ(r.sequence("units", 2).size(), 2u);
  EXPECT_EQ(r.sequence("units")[1].get<std::string>("name"), "b");
  EXPECT_TRUE(r.sequence("absent").empty());
}

TEST(YamlReader, AWrongTypeIsAnErrorNamingTheKeyNeverTheDefault) {
  const YamlReader w = YamlReader::parse(kText, "test").child("wheels");
  EXPECT_EQ(errorOf([&] { w.get<int>("radius"); }),
            "wheels.radius has the wrong type (expected an integer)");
  EXPECT_EQ(errorOf([&] { w.get<int>("radius", 7); }),
            "wheels.radius has the wrong type (expected an integer)");
  EXPECT_EQ(errorOf([&] { w.get<bool>("count", false); }),
            "wheels.count has the wrong type (expected true or false)");
  EXPECT_EQ(errorOf([&] { w.get<double>("name", 1.0); }),
            "wheels.name has the wrong type (expected a number)");
  EXPECT_EQ(errorOf([&] { w.get<std::string>("list", "x"); }),
            "wheels.list has the wrong type (expected a string)");
  // yaml-cpp would read a null as the string "null".
  EXPECT_EQ(errorOf([&] { w.get<std::string>("empty", "x"); }),
            "wheels.empty has the wrong type (expected a string)");
  EXPECT_EQ(errorOf([&] { w.get<double>("list"); }),
            "wheels.list has the wrong type (expected a number)");
}

TEST(YamlReader, ErrorsNameTheFileTheKeyAndTheRule) {
  const std::string path = "/tmp/yaml_reader_test.yaml";
  std::ofstream(path) << kText;
  const YamlReader r = YamlReader::loadFile(path);
  std::remove(path.c_str());
  const YamlReader w = r.child("wheels");
  EXPECT_EQ(errorOf([&] { w.get<double>("track"); }), path + ": wheels.track is missing");
  EXPECT_EQ(errorOf([&] { r.child("sonar"); }), path + ": sonar is missing");
  EXPECT_EQ(errorOf([] { YamlReader::parse("r: -1", "t").positive("r", 1.0); }),
            "r must be a positive number");
  EXPECT_EQ(errorOf([] { YamlReader::parse("r: -1", "t").nonNegative("r", 1.0); }),
            "r must be zero or positive");
  EXPECT_EQ(errorOf([&] { w.number("count", 0.0, 2.0); }),
            path + ": wheels.count = 3 is outside [0, 2]");
  EXPECT_EQ(errorOf([&] { r.sequence("units")[1].finite("x"); }),
            path + ": units[1].x must be a finite number");
  EXPECT_EQ(errorOf([&] { r.sequence("units", 3); }), path + ": units must list exactly 3 entries");
  EXPECT_EQ(errorOf([&] { r.sequence("wheels"); }), path + ": wheels must be a list");
  EXPECT_EQ(std::string(w.error("radius and track disagree").what()),
            path + ": wheels: radius and track disagree");
  EXPECT_EQ(std::string(r.error("empty").what()), path + ": empty");
  EXPECT_NE(
      errorOf([] { YamlReader::loadFile("/nonexistent/x.yaml"); }).find("/nonexistent/x.yaml"),
      std::string::npos);
  EXPECT_NE(errorOf([] { YamlReader::parse("a: [", "the map"); }).find("the map is not valid YAML"),
            std::string::npos);
}

TEST(YamlReader, UnknownKeysAreListedAndRejected) {
  const YamlReader r = YamlReader::parse(kText, "test");
  const YamlReader w = r.child("wheels");
  EXPECT_EQ(w.unknownKeys({"radius", "count", "name", "enabled"}),
            (std::vector<std::string>{"empty", "list"}));
  EXPECT_NO_THROW(w.expectKeys({"radius", "count", "name", "enabled", "empty", "list"}));
  EXPECT_EQ(errorOf([&] { r.expectKeys({"wheels"}); }), "units is not a known key (known: wheels)");
  EXPECT_EQ(errorOf([&] { r.child("units").expectKeys({"x"}); }), "units: must be a map of keys");
  EXPECT_NO_THROW(w.childOrEmpty("empty").expectKeys({}));
}

TEST(YamlReader, AssignmentRebindsAndLeavesTheTreeAlone) {
  const YamlReader root = YamlReader::parse(kText, "test");
  YamlReader r = root;
  r = r.child("wheels");  // with YAML::Node's assignment this would overwrite the root
  EXPECT_EQ(r.path(), "wheels");
  EXPECT_TRUE(root.has("units"));
  EXPECT_EQ(root.child("wheels").get<int>("count"), 3);
}

TEST(YamlReader, RosStyleKeyPaths) {
  const YamlReader r(YAML::Load("encoders: {speed_margin: fast}"), "", "/robot_driver", '/');
  EXPECT_EQ(errorOf([&] { r.child("encoders").positive("speed_margin", 1.5); }),
            "/robot_driver/encoders/speed_margin has the wrong type (expected a number)");
  EXPECT_EQ(r.name("odom_frame"), "/robot_driver/odom_frame");
}

}  // namespace
}  // namespace config
}  // namespace robot_driver
