// Seeded randomness: every planner and simulator takes a seed, so equal seeds give equal runs.
#pragma once

#include <cstdint>
#include <random>

namespace manava {

/// A small deterministic generator (mt19937_64) with the few draws manava needs.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : gen_(seed) {}
  double uniform(double lo = 0.0, double hi = 1.0) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
  double normal(double mean = 0.0, double stddev = 1.0) { return std::normal_distribution<double>(mean, stddev)(gen_); }
  int uniformInt(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen_); }
  bool bernoulli(double p) { return std::bernoulli_distribution(p)(gen_); }
  std::mt19937_64& engine() { return gen_; }

 private:
  std::mt19937_64 gen_;
};

}  // namespace manava
