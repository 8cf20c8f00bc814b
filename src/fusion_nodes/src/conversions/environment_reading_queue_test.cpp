#include "fusion_nodes/environment_reading_queue.h"

#include <gtest/gtest.h>

#include <vector>

namespace fusion_nodes {
namespace {

ReadingQueueParams params() {
  ReadingQueueParams p;
  p.max_age_s = 3.0;
  p.future_tolerance_s = 0.2;  // the tests' own, not the default
  p.tf_wait_s = 1.0;
  p.capacity = 4;
  return p;
}

TEST(ReadingQueue, StaleAndFutureReadingsAreRejectedByReason) {
  ReadingQueue<int> q(params());
  EXPECT_EQ(q.push(1, 0.0, 100.0), Admission::kStale);     // no stamp
  EXPECT_EQ(q.push(2, 96.9, 100.0), Admission::kStale);    // 3.1 s old
  EXPECT_EQ(q.push(3, 100.3, 100.0), Admission::kFuture);  // 0.3 s ahead
  EXPECT_EQ(q.push(4, 100.1, 100.0), Admission::kQueued);  // within the tolerance
  EXPECT_EQ(q.push(5, 97.5, 100.0), Admission::kQueued);
  EXPECT_EQ(q.counts().stale, 2u);
  EXPECT_EQ(q.counts().future, 1u);
  EXPECT_EQ(q.counts().total(), 3u);
  EXPECT_EQ(q.size(), 2u);
}

// Today's failure: a reading stamped in the future waited forever and blocked its sensor. Here
// it waits tf_wait_s past its stamp at most, and the readings behind it are fused meanwhile.
TEST(ReadingQueue, AReadingWithoutTransformNeitherBlocksNorWaitsForever) {
  ReadingQueue<int> q(params());
  q.push(1, 100.15, 100.0);  // ahead: its transform does not exist yet
  q.push(2, 99.9, 100.0);
  q.push(3, 99.95, 100.0);
  std::vector<int> fused;
  auto fuse = [&](const int& r) {
    if (r == 1) return false;  // never transformable
    fused.push_back(r);
    return true;
  };
  q.process(100.0, fuse);
  EXPECT_EQ(fused, (std::vector<int>{2, 3}));
  EXPECT_EQ(q.size(), 1u);
  q.process(101.1, fuse);  // 0.95 s past its stamp: still waiting
  EXPECT_EQ(q.size(), 1u);
  EXPECT_EQ(q.counts().untransformable, 0u);
  q.process(101.2, fuse);  // 1.05 s past it: dropped
  EXPECT_EQ(q.size(), 0u);
  EXPECT_EQ(q.counts().untransformable, 1u);
}

TEST(ReadingQueue, BoundedTheOldestDroppedAndCounted) {
  ReadingQueue<int> q(params());
  for (int i = 0; i < 10; ++i) q.push(i, 100.0 + 0.01 * i, 100.1);
  EXPECT_EQ(q.size(), 4u);
  EXPECT_EQ(q.counts().overflow, 6u);
  std::vector<int> fused;
  q.process(100.1, [&](const int& r) {
    fused.push_back(r);
    return true;
  });
  EXPECT_EQ(fused, (std::vector<int>{6, 7, 8, 9}));  // the newest kept, in order
}

TEST(ReadingQueue, InvalidParametersAreNamed) {
  ReadingQueueParams p = params();
  p.capacity = 0;
  EXPECT_THROW(ReadingQueue<int>{p}, std::invalid_argument);
  p = params();
  p.future_tolerance_s = -1.0;
  EXPECT_THROW(ReadingQueue<int>{p}, std::invalid_argument);
  p = params();
  p.tf_wait_s = 0.0;
  EXPECT_THROW(ReadingQueue<int>{p}, std::invalid_argument);
}

}  // namespace
}  // namespace fusion_nodes
