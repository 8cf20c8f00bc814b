#include "planner_quadtree/core/config/planner_parameters.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace planner_quadtree {
namespace {

const std::string kFile = std::string(PLANNER_CONFIG_DIR) + "/planner.yaml";

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string loadText(const std::string& text, PlannerParameters& p) {
  const std::string path = ::testing::TempDir() + "planner_parameters_test.yaml";
  std::ofstream(path) << text;
  const std::string why = loadPlannerParameters(path, p);
  std::remove(path.c_str());
  return why;
}

// The documented file and the structs' defaults are the same numbers.
TEST(PlannerParameters, TheYamlFileHoldsTheDefaults) {
  PlannerParameters p;
  p.navigator.max_speed = 99.0;  // overwritten by the file
  ASSERT_EQ(loadPlannerParameters(kFile, p), "");
  const PlannerParameters d;
  EXPECT_EQ(p.planner.global.quadtree.thresholds.occupied,
            d.planner.global.quadtree.thresholds.occupied);
  EXPECT_EQ(p.planner.global.quadtree.thresholds.free, d.planner.global.quadtree.thresholds.free);
  EXPECT_EQ(p.planner.global.quadtree.thresholds.unknown_as,
            d.planner.global.quadtree.thresholds.unknown_as);
  EXPECT_EQ(p.planner.global.quadtree.min_cell_size, d.planner.global.quadtree.min_cell_size);
  EXPECT_EQ(p.planner.global.quadtree.refined_cell_size,
            d.planner.global.quadtree.refined_cell_size);
  EXPECT_EQ(p.planner.global.roadmap.robot_size_x, d.planner.global.roadmap.robot_size_x);
  EXPECT_EQ(p.planner.global.roadmap.robot_size_y, d.planner.global.roadmap.robot_size_y);
  EXPECT_EQ(p.planner.global.roadmap.footprint_visibility,
            d.planner.global.roadmap.footprint_visibility);
  EXPECT_EQ(p.planner.global.search, d.planner.global.search);
  EXPECT_EQ(p.planner.global.refinement.path_distance, d.planner.global.refinement.path_distance);
  EXPECT_EQ(p.planner.global.refinement.keep_radius, d.planner.global.refinement.keep_radius);
  EXPECT_EQ(p.planner.local.window_size, d.planner.local.window_size);
  EXPECT_EQ(p.planner.local.safety_radius, d.planner.local.safety_radius);
  EXPECT_EQ(p.zones.safety_radius, d.zones.safety_radius);
  EXPECT_EQ(p.zones.corridor_half_width, d.zones.corridor_half_width);
  EXPECT_EQ(p.navigator.max_speed, d.navigator.max_speed);
  EXPECT_EQ(p.navigator.lookahead_min, d.navigator.lookahead_min);
  EXPECT_EQ(p.navigator.lookahead_time, d.navigator.lookahead_time);
  EXPECT_EQ(p.navigator.deceleration, d.navigator.deceleration);
  EXPECT_EQ(p.navigator.stop_distance, d.navigator.stop_distance);
  EXPECT_EQ(p.navigator.deviation_margin, d.navigator.deviation_margin);
  EXPECT_EQ(p.navigator.correction_speed, d.navigator.correction_speed);
  EXPECT_EQ(p.navigator.goal_tolerance, d.navigator.goal_tolerance);
  EXPECT_EQ(p.motor.drive.track, d.motor.drive.track);
  EXPECT_EQ(p.motor.drive.max_wheel_speed, d.motor.drive.max_wheel_speed);
  EXPECT_EQ(p.motor.drive.max_yaw_rate, d.motor.drive.max_yaw_rate);
  EXPECT_EQ(p.motor.drive.control_period, d.motor.drive.control_period);
  EXPECT_EQ(p.motor.drive.rotate_in_place, d.motor.drive.rotate_in_place);
  EXPECT_EQ(p.motor.gains.k_tangential, d.motor.gains.k_tangential);
  EXPECT_EQ(p.motor.gains.k_normal, d.motor.gains.k_normal);
  EXPECT_EQ(p.motor.gains.k_heading, d.motor.gains.k_heading);
  EXPECT_EQ(p.motor.safety.setpoint_timeout, d.motor.safety.setpoint_timeout);
  EXPECT_EQ(p.motor.safety.pose_timeout, d.motor.safety.pose_timeout);
  EXPECT_EQ(p.motor.safety.max_position_std, d.motor.safety.max_position_std);
  EXPECT_EQ(p.motor.safety.max_heading_std, d.motor.safety.max_heading_std);
}

TEST(PlannerParameters, RefusesUnknownMissingWrongAndBadValues) {
  const std::string text = readFile(kFile);
  PlannerParameters p;
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  EXPECT_NE(loadText(text + "extra:\n  x: 1\n", p).find("unknown section"), std::string::npos);
  EXPECT_NE(loadText(edited("  k_normal:", "  k_normall:"), p).find("unknown key"),
            std::string::npos);
  EXPECT_NE(loadText(edited("  track: 0.5", "  # track"), p).find("missing drive.track"),
            std::string::npos);
  EXPECT_NE(loadText(edited("search: astar", "search: bfs"), p).find("astar or dijkstra"),
            std::string::npos);
  EXPECT_NE(loadText(edited("max_speed: 0.1", "max_speed: fast"), p).find("wrong type"),
            std::string::npos);
  // Out-of-range values name their key.
  EXPECT_NE(loadText(edited("window_size: 2.5", "window_size: -1"), p)
                .find("local_planner.window_size = -1: window_size must be > 0"),
            std::string::npos);
  EXPECT_NE(
      loadText(edited("max_speed: 0.1", "max_speed: -0.1"), p).find("navigator.max_speed = -0.1: "),
      std::string::npos);
  EXPECT_NE(loadText(edited("free_threshold: 0.64", "free_threshold: 0.7"), p)
                .find("quadtree.free_threshold = 0.7: "),
            std::string::npos);
  EXPECT_NE(loadPlannerParameters("/nonexistent/planner.yaml", p), "");
}

}  // namespace
}  // namespace planner_quadtree
