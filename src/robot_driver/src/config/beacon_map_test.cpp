#include "robot_driver/config/beacon_map.h"

#include <gtest/gtest.h>

namespace robot_driver {
namespace config {
namespace {

std::string errorOf(const std::string& yaml) {
  try {
    parseBeaconMap(yaml);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << yaml;
  return "";
}

TEST(BeaconMap, UnknownKeysAndWrongTypesAreErrorsNamingTheKey) {
  EXPECT_EQ(errorOf("frame: map\nemiters: []\n"),
            "emiters is not a known key (known: frame, emitters)");
  EXPECT_EQ(errorOf("emitters:\n  - {name: a, x: 0, y: 0, z: 0, height: 2}\n"),
            "emitters[0].height is not a known key (known: name, x, y, z)");
  EXPECT_EQ(errorOf("emitters:\n  - {name: a, x: [0], y: 0, z: 0}\n"),
            "emitters[0].x has the wrong type (expected a number)");
  EXPECT_EQ(errorOf("frame: [map]\nemitters:\n  - {name: a, x: 0, y: 0, z: 0}\n"),
            "frame has the wrong type (expected a string)");
}

}  // namespace
}  // namespace config
}  // namespace robot_driver
