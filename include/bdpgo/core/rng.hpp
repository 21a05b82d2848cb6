// A seeded random number generator. Every random choice in bdpgo draws from one of these, built
// from a seed in the options, so the same inputs give the same outputs on every platform: the
// engine (mt19937_64) is fully specified by the standard, and the distributions are our own
// rather than the library's implementation-defined ones.
#pragma once

#include <cstdint>
#include <random>

namespace bdpgo {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1).
  double Uniform();
  // Uniform in [low, high).
  double Uniform(double low, double high) { return low + (high - low) * Uniform(); }
  // Uniform integer in [0, n), n > 0.
  std::uint64_t UniformIndex(std::uint64_t n);
  // Standard normal (Box–Muller).
  double Normal();
  double Normal(double mean, double stddev) { return mean + stddev * Normal(); }
  // A generator for a sub-task, seeded from this one, so sub-tasks stay reproducible on their own.
  Rng Fork() { return Rng(engine_()); }

 private:
  std::mt19937_64 engine_;
  bool has_spare_normal_ = false;
  double spare_normal_ = 0.0;
};

}  // namespace bdpgo
