#include "planner_quadtree/core/map/occupancy_grid.h"

#include <gtest/gtest.h>

#include <cmath>

namespace planner_quadtree {
namespace {

TEST(Classify, PercentAndProbabilityAgreeOnTheThesisThresholds) {
  const OccupancyThresholds t;  // occupied above 0.64
  EXPECT_EQ(classify(65.0f, ValueEncoding::Percent, t), CellClass::Occupied);
  EXPECT_EQ(classify(64.0f, ValueEncoding::Percent, t), CellClass::Free);
  EXPECT_EQ(classify(-1.0f, ValueEncoding::Percent, t), CellClass::Unknown);
  EXPECT_EQ(classify(0.65f, ValueEncoding::Probability, t), CellClass::Occupied);
  EXPECT_EQ(classify(0.5f, ValueEncoding::Probability, t), CellClass::Free);
  EXPECT_EQ(classify(NAN, ValueEncoding::Probability, t), CellClass::Unknown);
}

TEST(Classify, BandBetweenTheThresholdsIsUnknown) {
  OccupancyThresholds t;
  t.free = 0.4;
  EXPECT_EQ(classify(0.5f, ValueEncoding::Probability, t), CellClass::Unknown);
  EXPECT_EQ(classify(0.3f, ValueEncoding::Probability, t), CellClass::Free);
  t.free = 0.7;
  EXPECT_FALSE(validateThresholds(t).empty());
}

TEST(ValidateGrid, ReportsWhatIsWrong) {
  OccupancyGrid g = OccupancyGrid::filled(4, 3, 0.1, 0.0f);
  EXPECT_EQ(validateGrid(g), "");
  g.at(1, 1) = 150.0f;
  EXPECT_NE(validateGrid(g).find("outside"), std::string::npos);
  g.at(1, 1) = -1.0f;
  EXPECT_EQ(validateGrid(g), "");
  g.values.pop_back();
  EXPECT_NE(validateGrid(g).find("values"), std::string::npos);
  g = OccupancyGrid::filled(4, 3, NAN, 0.0f);
  EXPECT_NE(validateGrid(g).find("resolution"), std::string::npos);
  g = OccupancyGrid::filled(0, 3, 0.1, 0.0f);
  EXPECT_NE(validateGrid(g).find("size"), std::string::npos);
}

TEST(OccupancyGrid, FillClipsAndPointsMapToCells) {
  OccupancyGrid g = OccupancyGrid::filled(4, 4, 0.5, 0.0f);
  g.origin_x = -1.0;
  g.fill({2, 2, 9, 9}, 100.0f);
  EXPECT_EQ(g.at(3, 3), 100.0f);
  EXPECT_EQ(g.at(1, 3), 0.0f);
  EXPECT_TRUE(g.containsPoint({0.9, 1.9}));
  EXPECT_FALSE(g.containsPoint({1.1, 1.0}));
  EXPECT_DOUBLE_EQ(g.toWorld(2, 0).x(), 0.0);
}

}  // namespace
}  // namespace planner_quadtree
