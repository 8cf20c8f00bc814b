#pragma once
// Deterministic random numbers. Every noise source of the simulator draws from its own
// stream, seeded from the run's seed and the stream's name, so that one seed reproduces a run
// exactly and adding a sensor or a fault does not change the noise of the others. The
// generator (xoshiro256**) and the Gaussian (Marsaglia's polar method) are implemented here,
// not taken from <random>, whose distributions differ between standard libraries.

#include <cstdint>
#include <string_view>

namespace robot_sim {

class RandomStream {
 public:
  RandomStream(uint64_t seed, std::string_view name);

  uint64_t next();
  // Uniform in [0, 1).
  double uniform();
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  // Zero-mean normal with the given standard deviation.
  double gaussian(double stddev = 1.0);
  bool bernoulli(double probability) { return uniform() < probability; }
  // Uniform integer in [0, n).
  uint64_t below(uint64_t n);

 private:
  uint64_t state_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// A first-order Gauss-Markov process: exponentially correlated noise with a stationary
// standard deviation `stddev` and correlation time `tau` (white noise when tau <= 0).
class GaussMarkov {
 public:
  GaussMarkov(double stddev, double tau) : stddev_(stddev), tau_(tau) {}
  // Advances by dt seconds and returns the new value.
  double step(double dt, RandomStream& random);
  double value() const { return value_; }
  void start(RandomStream& random) { value_ = random.gaussian(stddev_); }

 private:
  double stddev_;
  double tau_;
  double value_ = 0.0;
};

}  // namespace robot_sim
