#pragma once
// The environment sensor node's queue of readings waiting for their transforms (the role of
// tf2_ros::MessageFilter, for a pose composed of two transforms: map -> robot and robot ->
// sensor). ROS-free: times are seconds on one clock (ROS time). A reading is
//   - rejected as stale when its stamp is zero or older than max_age_s,
//   - rejected as future when stamped more than future_tolerance_s ahead,
//   - fused as soon as its transforms are there (readings waiting never block each other),
//   - dropped as untransformable once tf_wait_s past its stamp without them,
//   - dropped as overflow, the oldest first, when more than capacity wait,
// and every rejection is counted by reason.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <stdexcept>
#include <string>
#include <utility>

namespace fusion_nodes {

struct ReadingQueueParams {
  double max_age_s = 3.0;
  // Readings through the driver at 10x real time arrive up to ~0.25 s of ROS time ahead of the
  // receiving node's /clock (its clock lags by a few wall ms); slower builds lag more.
  double future_tolerance_s = 2.0;
  double tf_wait_s = 1.0;
  std::size_t capacity = 50;

  // Throws std::invalid_argument naming the parameter (non-finite, negative, zero capacity).
  void validate() const {
    auto check = [](double v, const char* name, bool zero_ok) {
      if (!(v >= 0.0) || !(v < 1e300) || (!zero_ok && v == 0.0)) {
        throw std::invalid_argument(
            std::string("reading queue: ") + name +
            (zero_ok ? " must be finite and >= 0" : " must be finite and positive"));
      }
    };
    check(max_age_s, "max_stamp_age_s", false);
    check(future_tolerance_s, "future_tolerance_s", true);
    check(tf_wait_s, "tf_wait_s", false);
    if (capacity == 0) throw std::invalid_argument("reading queue: max_pending must be >= 1");
  }
};

struct ReadingQueueCounts {
  std::uint64_t stale = 0;
  std::uint64_t future = 0;
  std::uint64_t untransformable = 0;
  std::uint64_t overflow = 0;
  std::uint64_t total() const { return stale + future + untransformable + overflow; }
};

enum class Admission { kQueued, kStale, kFuture };

template <typename Reading>
class ReadingQueue {
 public:
  explicit ReadingQueue(const ReadingQueueParams& params) : params_(params) { params_.validate(); }

  // Queues a reading stamped `stamp` (0: no stamp) at time `now`, or rejects it.
  Admission push(Reading reading, double stamp, double now) {
    if (stamp == 0.0 || now - stamp > params_.max_age_s) {
      ++counts_.stale;
      return Admission::kStale;
    }
    if (stamp - now > params_.future_tolerance_s) {
      ++counts_.future;
      return Admission::kFuture;
    }
    if (waiting_.size() >= params_.capacity) {
      waiting_.pop_front();
      ++counts_.overflow;
    }
    waiting_.push_back({std::move(reading), stamp});
    return Admission::kQueued;
  }

  // Offers every waiting reading, oldest first, to try_fuse(const Reading&) -> bool (true: its
  // transforms were there and it was used); drops those tf_wait_s past their stamp.
  template <typename TryFuse>
  void process(double now, TryFuse&& try_fuse) {
    for (auto it = waiting_.begin(); it != waiting_.end();) {
      if (try_fuse(static_cast<const Reading&>(it->reading))) {
        it = waiting_.erase(it);
      } else if (now - it->stamp > params_.tf_wait_s) {
        ++counts_.untransformable;
        it = waiting_.erase(it);
      } else {
        ++it;
      }
    }
  }

  std::size_t size() const { return waiting_.size(); }
  void clear() { waiting_.clear(); }
  const ReadingQueueCounts& counts() const { return counts_; }
  const ReadingQueueParams& params() const { return params_; }

 private:
  struct Waiting {
    Reading reading;
    double stamp;
  };
  ReadingQueueParams params_;
  std::deque<Waiting> waiting_;
  ReadingQueueCounts counts_;
};

}  // namespace fusion_nodes
