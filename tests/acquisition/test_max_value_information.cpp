// MES's information formula against the definition, by brute force:
// I = H[N(0, 1)] - H[q] with q(s) = phi(s) Phi((gamma - rho s)/kappa) / Phi(gamma),
// the density of the standardised observation given the truncation,
// integrated on a fine grid.
#include "max_value_information.hpp"
#include "min_value_gumbel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace acq = mfal::plugins::acquisition;

namespace {

double phi(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2 * M_PI); }
double cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double brute_force(double gamma, double rho2) {
  const double rho = std::sqrt(rho2), kappa = std::sqrt(1 - rho2);
  const int n = 400000;
  const double lo = -14, hi = 14, h = (hi - lo) / n;
  double neg_entropy = 0.0;  // ∫ q log q
  for (int i = 0; i <= n; ++i) {
    const double s = lo + i * h;
    const double q = phi(s) * cdf((gamma - rho * s) / kappa) / cdf(gamma);
    if (q > 0) neg_entropy += (i == 0 || i == n ? 0.5 : 1.0) * h * q * std::log(q);
  }
  return 0.5 * std::log(2 * M_PI * M_E) + neg_entropy;
}

}  // namespace

TEST(MaxValueInformation, MatchesTheDefinition) {
  for (double gamma : {-1.5, -0.3, 0.0, 0.8, 2.0}) {
    for (double rho2 : {0.05, 0.3, 0.7, 0.95, 0.999}) {
      const double exact = brute_force(gamma, rho2);
      EXPECT_NEAR(mfal::plugins::acquisition::max_value_information(gamma, rho2, 32), exact, 2e-4 + 1e-3 * exact)
          << "gamma " << gamma << " rho2 " << rho2;
    }
  }
}

TEST(MaxValueInformation, Limits) {
  using mfal::plugins::acquisition::max_value_information;
  EXPECT_EQ(max_value_information(0.7, 0.0, 32), 0.0);
  // rho = 1: Wang & Jegelka's closed form gamma phi / (2 Phi) - log Phi.
  for (double gamma : {-2.0, 0.0, 1.5}) {
    const double closed = gamma * phi(gamma) / (2 * cdf(gamma)) - std::log(cdf(gamma));
    EXPECT_NEAR(max_value_information(gamma, 1.0, 32), closed, 1e-12);
  }
  // More correlation, more information.
  EXPECT_LT(max_value_information(0.2, 0.3, 32), max_value_information(0.2, 0.6, 32));
}

// The Gumbel approximation of the minimum value against brute force: draws
// of independent candidates N(mean_j, sd_j²), the minimum of each draw.
namespace {

std::vector<double> brute_force_minima(const std::vector<double> &mean, const std::vector<double> &sd, int draws,
                                       uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<double> out(draws);
  for (double &m : out) {
    m = HUGE_VAL;
    for (size_t j = 0; j < mean.size(); ++j) m = std::min(m, mean[j] + sd[j] * normal(rng));
  }
  std::sort(out.begin(), out.end());
  return out;
}

double fraction_above(const std::vector<double> &v, double y) {
  return static_cast<double>(std::count_if(v.begin(), v.end(), [&](double f) { return f > y; })) / v.size();
}

double quantile_of(const std::vector<double> &sorted, double q) { return sorted[static_cast<size_t>(q * sorted.size())]; }

// Wang & Jegelka's fit matches the median and the interquartile range (a
// Gumbel has two parameters, so not each quartile).
void expect_median_and_spread(const acq::MinGumbel &g, const std::vector<double> &truth, double tolerance) {
  EXPECT_NEAR(g.quantile(0.5), quantile_of(truth, 0.5), tolerance);
  EXPECT_NEAR(g.quantile(0.75) - g.quantile(0.25), quantile_of(truth, 0.75) - quantile_of(truth, 0.25), tolerance);
}

}  // namespace

// One dominant candidate N(0, 1) among 50 at N(8, 1): f* is N(0, 1) to
// within Φ(-8)·50, so half the samples lie above the smallest mean. (The old
// fit stopped its search and its samples at the smallest mean: scale 0.5 of
// the true one, no sample above 0.)
TEST(MinValueGumbel, DominantCandidateMatchesBruteForce) {
  std::vector<double> mean(51, 8.0), sd(51, 1.0);
  mean[0] = 0.0;
  const std::vector<double> truth = brute_force_minima(mean, sd, 200000, 1);
  const acq::MinGumbel g = acq::fit_min_gumbel(mean, sd);
  expect_median_and_spread(g, truth, 0.01);
  const std::vector<double> samples = acq::sample_min_values(g, 200000, 2);
  EXPECT_NEAR(fraction_above(samples, 0.0), fraction_above(truth, 0.0), 0.005);
  EXPECT_NEAR(fraction_above(truth, 0.0), 0.5, 0.005);
  std::printf("dominant: Gumbel quartiles %.4f %.4f %.4f, brute force %.4f %.4f %.4f; P[f* > 0] %.4f vs %.4f\n",
              g.quantile(0.25), g.quantile(0.5), g.quantile(0.75), quantile_of(truth, 0.25), quantile_of(truth, 0.5),
              quantile_of(truth, 0.75), fraction_above(samples, 0.0), fraction_above(truth, 0.0));
}

// Many comparable candidates (the Gumbel regime): the fitted median and
// spread are the brute-force ones, the whole sampled distribution is within 0.02 of the
// brute-force one (Kolmogorov-Smirnov distance), and the fit scales with y.
TEST(MinValueGumbel, ManyCandidatesMatchBruteForceAtEveryScale) {
  std::mt19937_64 rng(3);
  std::vector<double> mean(300), sd(300);
  for (size_t j = 0; j < mean.size(); ++j) {
    mean[j] = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    sd[j] = 0.1 + 0.3 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  }
  const std::vector<double> truth = brute_force_minima(mean, sd, 100000, 4);
  const acq::MinGumbel g = acq::fit_min_gumbel(mean, sd);
  const double spread = quantile_of(truth, 0.75) - quantile_of(truth, 0.25);
  expect_median_and_spread(g, truth, 0.01 * spread);
  std::vector<double> samples = acq::sample_min_values(g, 100000, 5);
  std::sort(samples.begin(), samples.end());
  double ks = 0.0;
  for (double y : truth) {
    const double a = static_cast<double>(std::upper_bound(samples.begin(), samples.end(), y) - samples.begin());
    const double b = static_cast<double>(std::upper_bound(truth.begin(), truth.end(), y) - truth.begin());
    ks = std::max(ks, std::abs(a - b) / truth.size());
  }
  std::printf("many candidates: KS distance Gumbel vs brute force %.4f\n", ks);
  EXPECT_LT(ks, 0.02);
  for (int e = -6; e <= 6; ++e) {
    const double s = std::pow(10.0, e);
    std::vector<double> ms = mean, ss = sd;
    for (size_t j = 0; j < ms.size(); ++j) ms[j] *= s, ss[j] *= s;
    const acq::MinGumbel gs = acq::fit_min_gumbel(ms, ss);
    EXPECT_NEAR(gs.location / s, g.location, 1e-9 * spread) << "scale 1e" << e;
    EXPECT_NEAR(gs.scale / s, g.scale, 1e-9 * spread) << "scale 1e" << e;
  }
}
