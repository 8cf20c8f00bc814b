#include "fusion_core/state/local_enu_frame.h"

#include <gtest/gtest.h>

#include <limits>

namespace fusion_core {
namespace state {
namespace {

TEST(LocalEnuFrame, DatumFromTheFirstFixAndMetresAboutIt) {
  LocalEnuFrame frame;
  EXPECT_FALSE(frame.hasDatum());
  Eigen::Vector3d enu;
  ASSERT_TRUE(frame.toEnu({40.4168, -3.7038, 650.0}, enu));  // Madrid
  EXPECT_TRUE(frame.hasDatum());
  EXPECT_NEAR(enu.norm(), 0.0, 1e-9);
  // 0.001 degree of latitude is about 111 m north; of longitude, 111 cos(lat) m east.
  ASSERT_TRUE(frame.toEnu({40.4178, -3.7038, 650.0}, enu));
  EXPECT_NEAR(enu.y(), 111.0, 0.3);
  EXPECT_NEAR(enu.x(), 0.0, 1e-6);
  ASSERT_TRUE(frame.toEnu({40.4168, -3.7028, 650.0}, enu));
  EXPECT_NEAR(enu.x(), 111.32 * std::cos(40.4168 * M_PI / 180.0), 0.3);
  GeodeticPoint back;
  ASSERT_TRUE(frame.toGeodetic(enu, back));
  EXPECT_NEAR(back.longitude, -3.7028, 1e-10);
  EXPECT_NEAR(back.latitude, 40.4168, 1e-10);
}

TEST(LocalEnuFrame, ConfiguredDatumAndInvalidFixes) {
  LocalEnuFrame frame({40.0, -3.0, 0.0});
  Eigen::Vector3d enu(1.0, 2.0, 3.0);
  EXPECT_FALSE(frame.toEnu({91.0, 0.0, 0.0}, enu));
  EXPECT_FALSE(frame.toEnu({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0}, enu));
  EXPECT_EQ(enu, Eigen::Vector3d(1.0, 2.0, 3.0));
  ASSERT_TRUE(frame.toEnu({40.0, -3.0, 0.0}, enu));
  EXPECT_NEAR(enu.norm(), 0.0, 1e-9);
  EXPECT_FALSE(frame.setDatum({0.0, 200.0, 0.0}));
  LocalEnuFrame none;
  GeodeticPoint p;
  EXPECT_FALSE(none.toGeodetic(Eigen::Vector3d::Zero(), p));
}

}  // namespace
}  // namespace state
}  // namespace fusion_core
