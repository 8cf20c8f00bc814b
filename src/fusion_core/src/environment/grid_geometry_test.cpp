#include "fusion_core/environment/grid_geometry.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace fusion_core::environment {
namespace {

TEST(GridGeometry, WorldToCellAndBackWithFixedOrigin) {
  const GridGeometry g(0.1, -1.0, 2.0);
  EXPECT_EQ(g.cellOf(-1.0, 2.0), (CellIndex{0, 0}));
  EXPECT_EQ(g.cellOf(-0.95, 2.05), (CellIndex{0, 0}));
  EXPECT_EQ(g.cellOf(-1.01, 1.99), (CellIndex{-1, -1}));
  EXPECT_EQ(g.cellOf(0.0, 0.0), (CellIndex{10, -20}));
  for (int i = -30; i <= 30; i += 7) {
    for (int j = -30; j <= 30; j += 11) {
      EXPECT_EQ(g.cellOf(g.centerX(i), g.centerY(j)), (CellIndex{i, j}));
      EXPECT_NEAR(g.cornerX(i + 1) - g.cornerX(i), 0.1, 1e-12);
    }
  }
}

TEST(GridGeometry, RejectsBadResolution) {
  EXPECT_THROW(GridGeometry(0.0), std::invalid_argument);
  EXPECT_THROW(GridGeometry(-0.1), std::invalid_argument);
  EXPECT_THROW(GridGeometry(std::nan("")), std::invalid_argument);
  EXPECT_THROW(GridGeometry(0.1, INFINITY, 0.0), std::invalid_argument);
}

TEST(CellBox, IncludeIntersectAndCount) {
  CellBox box;
  EXPECT_TRUE(box.empty());
  EXPECT_EQ(box.cellCount(), 0);
  box.include(CellIndex{2, 3});
  box.include(CellIndex{-1, 5});
  EXPECT_EQ(box.min, (CellIndex{-1, 3}));
  EXPECT_EQ(box.max, (CellIndex{2, 5}));
  EXPECT_EQ(box.cellCount(), 12);
  EXPECT_TRUE(box.contains({0, 4}));
  EXPECT_FALSE(box.contains({3, 4}));
  const CellBox other = CellBox::of({1, 0}, {5, 3});
  const CellBox both = box.intersection(other);
  EXPECT_EQ(both, CellBox::of({1, 3}, {2, 3}));
  EXPECT_TRUE(box.intersection(CellBox::of({10, 10}, {11, 11})).empty());
}

}  // namespace
}  // namespace fusion_core::environment
