#include "manava/navigation/eval_stats.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "manava/core/random.h"

namespace manava::navigation {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  if (v.size() % 2) return v[m];
  const double hi = v[m];
  return 0.5 * (*std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m)) + hi);
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

namespace {

Estimate bootstrap(const std::vector<double>& v, int rounds, std::uint64_t seed,
                   const std::function<double(std::vector<double>)>& stat) {
  Estimate e;
  e.n = static_cast<int>(v.size());
  if (v.empty()) return e;
  e.value = stat(v);
  Rng rng(seed);
  std::vector<double> stats, sample(v.size());
  stats.reserve(static_cast<std::size_t>(rounds));
  for (int r = 0; r < rounds; ++r) {
    for (double& x : sample) x = v[static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(v.size()) - 1))];
    stats.push_back(stat(sample));
  }
  std::sort(stats.begin(), stats.end());
  const auto at = [&](double q) { return stats[static_cast<std::size_t>(std::lround(q * (stats.size() - 1)))]; };
  e.lo = at(0.025);
  e.hi = at(0.975);
  return e;
}

}  // namespace

Estimate bootstrapMedian(const std::vector<double>& v, int rounds, std::uint64_t seed) {
  return bootstrap(v, rounds, seed, [](std::vector<double> s) { return median(std::move(s)); });
}

Estimate bootstrapMean(const std::vector<double>& v, int rounds, std::uint64_t seed) {
  return bootstrap(v, rounds, seed, [](std::vector<double> s) { return mean(s); });
}

}  // namespace manava::navigation
