// Summary statistics of evaluation sets: medians (and means) with 95 % percentile-bootstrap
// confidence intervals, seeded so a report is reproducible.
#pragma once

#include <cstdint>
#include <vector>

namespace manava::navigation {

struct Estimate {
  double value = 0.0;  ///< the statistic on the sample
  double lo = 0.0;     ///< 2.5 % bootstrap quantile
  double hi = 0.0;     ///< 97.5 % bootstrap quantile
  int n = 0;
};

double median(std::vector<double> v);
double mean(const std::vector<double>& v);
/// Percentile bootstrap of the median (resamples with replacement, `rounds` times).
Estimate bootstrapMedian(const std::vector<double>& v, int rounds = 1000, std::uint64_t seed = 1);
/// The same for the mean (rates: a vector of 0/1).
Estimate bootstrapMean(const std::vector<double>& v, int rounds = 1000, std::uint64_t seed = 1);

}  // namespace manava::navigation
