#include "min_value_gumbel.hpp"

#include "gaussian.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace mfal::plugins::acquisition {

namespace {
constexpr double kQuartileZ = 0.67448975019608174;  // Phi^-1(3/4)
// A candidate this many sd above y adds log Phi(z) > -Phi(-10) = -7.6e-24 to
// log P[f* > y]: summed over 10^6 candidates still under half an ulp of the
// smallest target |log 3/4|, so dropping it moves a quartile by rounding.
constexpr double kNegligibleZ = 10.0;
}  // namespace

double MinGumbel::quantile(double u) const { return location + scale * std::log(-std::log1p(-u)); }

MinGumbel fit_min_gumbel(const std::vector<double> &mean, const std::vector<double> &sd) {
  const size_t m = mean.size();
  double largest_sd = 0.0;
  for (size_t i = 0; i < m; ++i) largest_sd = std::max(largest_sd, sd[i]);
  // log P[f* > y] = sum_i log Phi(z_i), z_i = (mean_i - y)/sd_i, is
  // decreasing and concave in y (log Phi is concave), so Newton's method
  // started right of a root stays right of it and converges monotonically
  // (each tangent lies above the function); from the left, its first step
  // lands right of the root. Each candidate alone bounds the quantile from
  // above, P[f* > y] <= Phi(z_i), so y_q <= min_i (mean_i + sd_i Phi^-1(q)),
  // and y_q <= the quantile above it: the starts. So y only decreases, from
  // the first start to the last step, and every z_i only grows: a candidate
  // past kNegligibleZ is dropped for good (most of them, once the model is
  // confident: the sums then run over the few that shape f*).
  std::vector<size_t> live(m);
  for (size_t i = 0; i < m; ++i) live[i] = i;
  auto quantile = [&](double q, double z_q, double start) {  // y with P[f* <= y] = q; z_q = Phi^-1(q)
    const double target = std::log1p(-q);
    double y = start;
    for (size_t i = 0; i < m; ++i) y = std::min(y, mean[i] + sd[i] * z_q);
    for (int it = 0; it < 100; ++it) {
      double value = 0.0, slope = 0.0;
      size_t kept = 0;
      for (size_t i : live) {
        const double z = (mean[i] - y) / sd[i];
        if (z > kNegligibleZ) continue;
        live[kept++] = i;
        const NormalTail t = normal_tail(z);
        value += t.log_cdf;
        slope -= t.hazard / sd[i];
      }
      live.resize(kept);
      const double step = (target - value) / slope;
      if (!(std::abs(step) > 1e-14 * largest_sd)) break;  // converged (quadratically: the error is ~ step²)
      y += step;
    }
    return y;
  };
  const double y75 = quantile(0.75, kQuartileZ, HUGE_VAL), y50 = quantile(0.5, 0.0, y75),
               y25 = quantile(0.25, -kQuartileZ, y50);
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
