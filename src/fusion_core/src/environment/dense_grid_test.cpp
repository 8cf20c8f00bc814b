#include "fusion_core/environment/dense_grid.h"

#include <gtest/gtest.h>

namespace fusion_core::environment {
namespace {

TEST(DenseGrid, GrowsInAlignedChunksKeepingEveryValue) {
  DenseGrid<int> grid(8, -1);
  EXPECT_TRUE(grid.bounds().empty());
  EXPECT_EQ(grid.get({3, 3}), -1);
  grid.growToInclude(CellIndex{3, 3});
  EXPECT_EQ(grid.bounds(), CellBox::of({0, 0}, {7, 7}));
  // Write a pattern, then grow in every direction, including negative indices.
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) grid[{x, y}] = 100 * x + y;
  EXPECT_TRUE(grid.growToInclude(CellIndex{-1, 20}));
  EXPECT_EQ(grid.bounds(), CellBox::of({-8, 0}, {7, 23}));
  EXPECT_TRUE(grid.growToInclude(CellIndex{30, -9}));
  EXPECT_EQ(grid.bounds(), CellBox::of({-8, -16}, {31, 23}));
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_EQ((grid[{x, y}]), 100 * x + y);
  EXPECT_EQ((grid[{-8, -16}]), -1);
  EXPECT_EQ((grid[{31, 23}]), -1);
  EXPECT_FALSE(grid.growToInclude(CellIndex{5, 5}));  // already stored: no reallocation
  EXPECT_EQ(grid.find({40, 0}), nullptr);
  ASSERT_NE(grid.find({1, 2}), nullptr);
  EXPECT_EQ(*grid.find({1, 2}), 102);
  EXPECT_EQ(grid.row(2)[1 - grid.bounds().min.x], 102);
  EXPECT_EQ(grid.memoryBytes(), 40u * 40u * sizeof(int));
}

TEST(DenseGrid, RejectsNonPositiveChunk) {
  EXPECT_THROW(DenseGrid<float>(0), std::invalid_argument);
}

}  // namespace
}  // namespace fusion_core::environment
