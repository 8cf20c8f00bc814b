#include "robot_sim/sim/event_queue.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace robot_sim {
namespace {

TEST(EventQueue, RunsByTimeThenPriorityThenOrder) {
  EventQueue q;
  std::vector<std::string> log;
  q.at(1.0, 2, [&](double) { log.push_back("c"); });
  q.at(1.0, 1, [&](double) { log.push_back("b"); });
  q.at(0.5, 9, [&](double) { log.push_back("a"); });
  q.at(1.0, 2, [&](double) { log.push_back("d"); });
  while (!q.empty()) q.runNext();
  EXPECT_EQ(log, (std::vector<std::string>{"a", "b", "c", "d"}));
}

TEST(EventQueue, PeriodicEventsDoNotAccumulateRounding) {
  EventQueue q;
  std::vector<double> times;
  q.every(0.13, 0.1, 0, [&](double t) { times.push_back(t); });
  while (q.nextTime() <= 0.13 + 9999 * 0.1) q.runNext();
  ASSERT_EQ(times.size(), 10000u);
  EXPECT_DOUBLE_EQ(times.back(), 0.13 + 9999 * 0.1);
  EXPECT_THROW(q.every(0, 0, 0, [](double) {}), std::invalid_argument);
}

TEST(EventQueue, ActionsMaySchedule) {
  EventQueue q;
  int fired = 0;
  q.at(1.0, 0, [&](double t) {
    for (int i = 0; i < 100; ++i) q.at(t + 0.01 * i, 0, [&](double) { ++fired; });
  });
  while (!q.empty()) q.runNext();
  EXPECT_EQ(fired, 100);
}

}  // namespace
}  // namespace robot_sim
