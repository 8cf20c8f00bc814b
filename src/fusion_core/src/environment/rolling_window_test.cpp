#include "fusion_core/environment/rolling_window.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace fusion_core::environment {
namespace {

TEST(RollingWindow, IsTheThesisLocalMapCentredOnTheRobot) {
  const GridGeometry g(0.1);
  const RollingWindow window(g, RollingWindowParams{});
  EXPECT_EQ(window.cells(), 25);  // 2.5 m at 10 cm (thesis Ch. 6)
  const CellBox box = window.around(1.23, -0.47);
  EXPECT_EQ(box.width(), 25);
  EXPECT_EQ(box.height(), 25);
  const CellIndex robot = g.cellOf(1.23, -0.47);
  EXPECT_EQ(box.min.x + 12, robot.x);
  EXPECT_EQ(box.min.y + 12, robot.y);
  EXPECT_EQ(RollingWindow(GridGeometry(0.05), RollingWindowParams{}).cells(), 51);  // odd
  EXPECT_TRUE(window.around(NAN, 0.0).empty());
}

TEST(RollingWindow, ExportsTheGlobalMapAroundTheRobotAndUnknownBeyondIt) {
  const GridGeometry g(0.1);
  GlobalMapParams params;
  params.export_mode = OccupancyExportMode::kTrinary;
  GlobalMap map(g, params);
  ASSERT_TRUE(map.addSensor("sonar"));
  for (std::int32_t x = 0; x < 40; ++x) {  // a wall along y = 0.55 from x = 0 to 4 m
    ASSERT_TRUE(map.setMessage("sonar", {x, 5}, 2.0f));
    ASSERT_TRUE(map.setMessage("sonar", {x, 2}, -2.0f));  // free before it
  }
  const RollingWindow window(g, RollingWindowParams{});
  OccupancyRaster out;
  ASSERT_TRUE(window.exportAround(map, 0.05, 0.05, OccupancyExportMode::kTrinary, out));
  ASSERT_EQ(out.width, 25);
  ASSERT_EQ(out.data.size(), 625u);
  EXPECT_NEAR(out.origin_x, -1.2, 1e-9);  // robot cell 0, cells -12 .. 12
  EXPECT_NEAR(out.origin_y, -1.2, 1e-9);
  EXPECT_EQ(out.at(12, 12 + 5), 100);  // the wall, 0.5 m ahead
  EXPECT_EQ(out.at(12, 12 + 2), 0);
  EXPECT_EQ(out.at(11, 12 + 5), -1);  // x = -1: nothing known there
  EXPECT_EQ(out.at(0, 0), -1);        // beyond the stored map
  // The window rolls with the robot: 3 m further the wall's end is at the window's left half.
  ASSERT_TRUE(window.exportAround(map, 3.55, 0.55, OccupancyExportMode::kTrinary, out));
  EXPECT_EQ(out.first_cell.x, 35 - 12);
  int wall = 0;
  for (std::int32_t c = 0; c < 25; ++c) wall += out.at(c, 12) == 100;
  EXPECT_EQ(wall, 5 + 12);  // x = 23 .. 39 of the window's row through the robot (y = 5)
  // Probability mode: the beliefs in percent.
  ASSERT_TRUE(window.exportAround(map, 0.05, 0.05, OccupancyExportMode::kProbability, out));
  EXPECT_EQ(out.at(12, 17), static_cast<int>(std::floor(100.0 / (1.0 + std::exp(-2.0)))));
  EXPECT_FALSE(window.exportAround(map, INFINITY, 0.0, OccupancyExportMode::kTrinary, out));
  EXPECT_TRUE(out.data.empty());
}

TEST(RollingWindow, RejectsBadParameters) {
  for (double size : {0.0, -1.0, double(NAN), double(INFINITY), 2000.0}) {
    RollingWindowParams p;
    p.size_m = size;
    EXPECT_THROW(RollingWindow(GridGeometry(0.1), p), std::invalid_argument) << size;
  }
}

}  // namespace
}  // namespace fusion_core::environment
