#include "fusion_core/environment/window_iterator.h"

#include <gtest/gtest.h>

#include <set>
#include <utility>

namespace fusion_core::environment {
namespace {

TEST(WindowIterator, VisitsEveryCellOfTheBoxOnceRowByRow) {
  const CellBox box = CellBox::of({-2, 3}, {4, 6});
  std::set<std::pair<int, int>> seen;
  int count = 0;
  CellIndex previous{box.min.x - 1, box.min.y};
  for (WindowIterator it(box); !it.isPastEnd(); ++it) {
    const CellIndex c = *it;
    EXPECT_TRUE(box.contains(c));
    EXPECT_EQ(it.column(), c.x - box.min.x);
    EXPECT_EQ(it.line(), c.y - box.min.y);
    // Row-major: x fastest.
    EXPECT_TRUE(c.y > previous.y || (c.y == previous.y && c.x == previous.x + 1));
    previous = c;
    seen.insert({c.x, c.y});
    ++count;
  }
  EXPECT_EQ(count, box.cellCount());
  EXPECT_EQ(static_cast<int>(seen.size()), count);
}

TEST(WindowIterator, EmptyBoxVisitsNothing) {
  int count = 0;
  for (WindowIterator it(CellBox{}); !it.isPastEnd(); ++it) ++count;
  EXPECT_EQ(count, 0);
}

}  // namespace
}  // namespace fusion_core::environment
