#pragma once
// Two-sided one-sample Kolmogorov-Smirnov statistic, for the packing generators' radius tests.
#include <algorithm>
#include <functional>
#include <vector>

namespace cobeam::test {

/// D = sup |F_n - F| of the sample x against the cumulative distribution cdf. Its asymptotic
/// critical value at alpha = 1e-3 is 1.9495 / sqrt(n).
inline double ks_statistic(std::vector<double> x, const std::function<double(double)>& cdf) {
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  double d = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = cdf(x[i]);
    d = std::max({d, (static_cast<double>(i) + 1.0) / n - f, f - static_cast<double>(i) / n});
  }
  return d;
}

}  // namespace cobeam::test
