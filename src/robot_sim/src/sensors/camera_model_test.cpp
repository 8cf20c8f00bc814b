#include "robot_sim/sensors/camera_model.h"

#include <gtest/gtest.h>

#include "../testing/test_worlds.h"

namespace robot_sim {
namespace {

TEST(CameraModel, RendersAWallAtItsDistanceAndHeight) {
  World w(testing::room(10.0), SurfaceParameters{}, {});
  w.setWallHeight(2.0);
  CameraParameters p;
  p.width = 160;
  p.height = 120;
  p.z = 1.0;
  p.noise_stddev = 0.0;
  RandomStream r(1, "camera");
  CameraFrame f;
  renderCamera(w, {5.9, 5.0, 0.0}, p, r, f);  // 4 m from the east wall's face
  ASSERT_EQ(f.rgb.size(), 160u * 120u * 3u);
  ASSERT_EQ(f.depth.size(), 160u * 120u);
  EXPECT_NEAR(f.fx, 80.0 / std::tan(p.field_of_view / 2), 1e-9);
  const int u = 80;
  EXPECT_NEAR(f.depth[60 * 160 + u], 4.0, 0.01);
  // The wall spans rows cy - fy (2 - 1) / 4 .. cy + fy * 1 / 4.
  const double top = f.cy - f.fy * 1.0 / 4.0, bottom = f.cy + f.fy * 1.0 / 4.0;
  auto grey = [&](int v) { return f.rgb[(static_cast<std::size_t>(v) * 160 + u) * 3]; };
  EXPECT_EQ(grey(static_cast<int>(top) + 2), grey(60));     // wall
  EXPECT_NE(grey(static_cast<int>(top) - 2), grey(60));     // ceiling above it
  EXPECT_NE(grey(static_cast<int>(bottom) + 2), grey(60));  // floor below it
  EXPECT_TRUE(std::isnan(f.depth[0 * 160 + u]));            // ceiling: nothing
  EXPECT_GT(f.depth[119 * 160 + u], 0.0f);                  // floor
}

TEST(CameraModel, ShowsMovingObstaclesInTheirColour) {
  MovingObstacleSpec s;
  s.name = "person";
  s.radius = 0.3;
  s.path = {{7.0, 5.0}};
  World w(testing::room(10.0), SurfaceParameters{}, {MovingObstacle(s)});
  CameraParameters p;
  p.width = 64;
  p.height = 48;
  p.noise_stddev = 0.0;
  RandomStream r(1, "camera");
  CameraFrame f;
  renderCamera(w, {5.0, 5.0, 0.0}, p, r, f);
  const uint8_t* px = &f.rgb[(24 * 64 + 32) * 3];
  EXPECT_GT(px[0], px[1] + 40);  // red
  EXPECT_NEAR(f.depth[24 * 64 + 32], 1.7, 0.06);
}

}  // namespace
}  // namespace robot_sim
