#include "min_value_gumbel.hpp"

#include "gaussian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace mfal::plugins::acquisition {

double MinGumbel::quantile(double u) const { return location + scale * std::log(-std::log1p(-u)); }

MinGumbel fit_min_gumbel(const std::vector<double> &mean, const std::vector<double> &sd) {
  const size_t m = mean.size();
  double largest_sd = 0.0, lo = std::numeric_limits<double>::infinity(), smallest_mean = lo;
  for (size_t i = 0; i < m; ++i) {
    largest_sd = std::max(largest_sd, sd[i]);
    lo = std::min(lo, mean[i] - 10.0 * sd[i]);
    smallest_mean = std::min(smallest_mean, mean[i]);
  }
  // Above smallest_mean + 10 sd the candidate with the smallest mean alone
  // makes P[f* > y] < Φ(-10).
  const double hi = smallest_mean + 10.0 * largest_sd;
  auto log_survival = [&](double y) {  // log P[f* > y], decreasing in y
    double s = 0.0;
    for (size_t i = 0; i < m; ++i) s += normal_log_cdf((mean[i] - y) / sd[i]);
    return s;
  };
  auto quantile = [&](double q) {  // y with P[f* <= y] = q, by bisection
    double a = lo, b = hi;
    const double target = std::log1p(-q);
    for (int it = 0; it < 100 && b - a > 1e-12 * largest_sd; ++it) {
      const double mid = 0.5 * (a + b);
      (log_survival(mid) > target ? a : b) = mid;
    }
    return 0.5 * (a + b);
  };
  const double y25 = quantile(0.25), y50 = quantile(0.5), y75 = quantile(0.75);
  MinGumbel g;
  // Quartiles of the minimum-Gumbel: y_q = a + b log(-log(1 - q)).
  g.scale = std::max((y75 - y25) / (std::log(std::log(4.0)) - std::log(std::log(4.0 / 3.0))), 1e-12 * largest_sd);
  g.location = y50 - g.scale * std::log(std::log(2.0));
  return g;
}

std::vector<double> sample_min_values(const MinGumbel &g, size_t count, uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x6a09e667f3bcc909ull);
  std::vector<double> out(count);
  for (double &f : out) f = g.quantile((static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53);  // u in (0, 1)
  return out;
}

}  // namespace mfal::plugins::acquisition
