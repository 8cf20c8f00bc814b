#include "planner_quadtree/core/quadtree/count_pyramid.h"

#include <gtest/gtest.h>

namespace planner_quadtree {
namespace {

TEST(CountPyramid, PadsToAPowerOfTwoWithOccupiedCells) {
  std::vector<CellClass> classes(3 * 2, CellClass::Free);
  classes[0] = CellClass::Unknown;
  CountPyramid p;
  p.build(classes, 3, 2);
  EXPECT_EQ(p.side(), 4);
  EXPECT_EQ(p.top(), 2);
  EXPECT_EQ(p.at(2, 0, 0).occupied, 16u - 6u);  // ten padding cells
  EXPECT_EQ(p.at(2, 0, 0).unknown, 1u);
  EXPECT_EQ(p.at(1, 0, 0).occupied, 0u);
  EXPECT_EQ(p.at(1, 1, 0).occupied, 2u);
}

TEST(CountPyramid, ChangeUpdatesEveryLevel) {
  std::vector<CellClass> classes(8 * 8, CellClass::Free);
  CountPyramid p;
  p.build(classes, 8, 8);
  p.change(5, 6, CellClass::Free, CellClass::Occupied);
  EXPECT_EQ(p.at(0, 5, 6).occupied, 1u);
  EXPECT_EQ(p.at(1, 2, 3).occupied, 1u);
  EXPECT_EQ(p.at(3, 0, 0).occupied, 1u);
  p.change(5, 6, CellClass::Occupied, CellClass::Unknown);
  EXPECT_EQ(p.at(3, 0, 0).occupied, 0u);
  EXPECT_EQ(p.at(3, 0, 0).unknown, 1u);
}

}  // namespace
}  // namespace planner_quadtree
