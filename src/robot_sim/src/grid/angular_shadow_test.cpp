#include "robot_sim/grid/angular_shadow.h"

#include <gtest/gtest.h>

namespace robot_sim {
namespace {

TEST(AngularShadow, MergesIntervalsAndTellsWhatIsHidden) {
  AngularShadow s(-0.2, 0.2);
  EXPECT_FALSE(s.covers(-0.05, 0.05));
  s.add(-0.1, 0.0);
  EXPECT_TRUE(s.covers(-0.08, -0.02));
  EXPECT_FALSE(s.covers(-0.08, 0.02));
  s.add(0.0, 0.1);  // touching intervals merge
  EXPECT_TRUE(s.covers(-0.08, 0.02));
  EXPECT_FALSE(s.full());
  s.add(0.15, 0.3);
  s.add(-0.5, -0.1);
  EXPECT_FALSE(s.full());
  EXPECT_FALSE(s.covers(0.11, 0.12));
  s.add(0.1, 0.15);
  EXPECT_TRUE(s.full());
}

TEST(AngularShadow, IgnoresWhatIsOutsideTheWatchedRange) {
  AngularShadow s(-0.2, 0.2);
  EXPECT_TRUE(s.covers(0.3, 0.4));  // nothing of it can be seen anyway
  s.add(0.3, 0.4);
  EXPECT_FALSE(s.covers(0.1, 0.2));
}

}  // namespace
}  // namespace robot_sim
