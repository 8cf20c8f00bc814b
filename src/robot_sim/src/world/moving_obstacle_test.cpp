#include "robot_sim/world/moving_obstacle.h"

#include <gtest/gtest.h>

namespace robot_sim {
namespace {

MovingObstacleSpec spec(MovingObstacleSpec::Mode mode) {
  MovingObstacleSpec s;
  s.name = "walker";
  s.speed = 1.0;
  s.mode = mode;
  s.start_time = 2.0;
  s.path = {{0, 0}, {4, 0}, {4, 3}};  // 7 m long
  return s;
}

TEST(MovingObstacle, WaitsThenFollowsItsPathAtConstantSpeed) {
  MovingObstacle o(spec(MovingObstacleSpec::Mode::kOnce));
  EXPECT_DOUBLE_EQ(o.poseAt(0.0).x, 0.0);
  EXPECT_DOUBLE_EQ(o.poseAt(2.0).x, 0.0);
  EXPECT_NEAR(o.poseAt(4.0).x, 2.0, 1e-12);
  EXPECT_NEAR(o.poseAt(4.0).yaw, 0.0, 1e-12);
  const Pose2 p = o.poseAt(7.5);  // 5.5 m: 1.5 m up the second leg
  EXPECT_NEAR(p.x, 4.0, 1e-12);
  EXPECT_NEAR(p.y, 1.5, 1e-12);
  EXPECT_NEAR(p.yaw, M_PI / 2, 1e-12);
  EXPECT_NEAR(o.poseAt(100).y, 3.0, 1e-12);  // stays at the end
  EXPECT_TRUE(o.velocityAt(100).isZero());
  EXPECT_NEAR(o.velocityAt(7.5).y(), 1.0, 1e-12);
}

TEST(MovingObstacle, PingPongComesBackAndLoopCloses) {
  MovingObstacle pp(spec(MovingObstacleSpec::Mode::kPingPong));
  const Pose2 back = pp.poseAt(2.0 + 7.0 + 1.0);  // 1 m back from the end
  EXPECT_NEAR(back.x, 4.0, 1e-12);
  EXPECT_NEAR(back.y, 2.0, 1e-12);
  EXPECT_NEAR(back.yaw, -M_PI / 2, 1e-12);
  EXPECT_NEAR(pp.poseAt(2.0 + 14.0).x, 0.0, 1e-12);

  MovingObstacle loop(spec(MovingObstacleSpec::Mode::kLoop));  // closes back to (0, 0): 12 m
  const Pose2 closing = loop.poseAt(2.0 + 7.0 + 2.5);
  EXPECT_NEAR(closing.x, 4.0 * 0.5, 1e-12);
  EXPECT_NEAR(closing.y, 3.0 * 0.5, 1e-12);
  EXPECT_NEAR(loop.poseAt(2.0 + 12.0).x, 0.0, 1e-12);
}

TEST(MovingObstacle, ShapesAndNormals) {
  MovingObstacleSpec s = spec(MovingObstacleSpec::Mode::kOnce);
  s.shape = MovingObstacleSpec::Shape::kBox;
  s.length = 1.0;
  s.width = 0.4;
  MovingObstacle box(s);
  const Pose2 pose{1, 1, 0};
  EXPECT_TRUE(box.contains(pose, {1.45, 1.15}));
  EXPECT_FALSE(box.contains(pose, {1.45, 1.25}));
  EXPECT_NEAR(box.surfaceNormal(pose, {1.5, 1.0}).x(), 1.0, 1e-12);
  EXPECT_NEAR(box.surfaceNormal(pose, {1.0, 0.8}).y(), -1.0, 1e-12);
  EXPECT_TRUE(box.surfaceNormal(pose, {1.5, 1.2}).isZero());  // corner
  EXPECT_EQ(box.outline(pose).size(), 4u);
}

TEST(MovingObstacle, RejectsBadSpecifications) {
  MovingObstacleSpec s = spec(MovingObstacleSpec::Mode::kOnce);
  s.path.clear();
  EXPECT_THROW(MovingObstacle{s}, std::invalid_argument);
  s = spec(MovingObstacleSpec::Mode::kOnce);
  s.speed = -1;
  EXPECT_THROW(MovingObstacle{s}, std::invalid_argument);
  s = spec(MovingObstacleSpec::Mode::kOnce);
  s.radius = 0;
  EXPECT_THROW(MovingObstacle{s}, std::invalid_argument);
}

}  // namespace
}  // namespace robot_sim
