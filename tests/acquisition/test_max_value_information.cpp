// MES's information formula against the definition, by a dense reference:
// I = H[N(0, 1)] - H[q] with q(s) = phi(s) Phi((gamma - rho s)/kappa) / Phi(gamma),
// the density of the standardised observation given the truncation,
// integrated in long double by Simpson's rule, 20,000 intervals on each of
// three pieces (the step of Phi at s = gamma/rho, width kappa/rho, has its
// own piece, so rho² = 1 - 1e-7 is resolved too).
#include "max_value_information.hpp"
#include "min_value_gumbel.hpp"
#include "negligible_information.hpp"
#include "quadrature.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace acq = mfal::plugins::acquisition;

namespace {

using Long = long double;

Long log_cdf(Long z) { return std::log(0.5L * std::erfc(-z / std::sqrt(2.0L))); }
Long log_pdf(Long z) { return -0.5L * z * z - 0.5L * std::log(2.0L * static_cast<Long>(M_PI)); }

Long dense_reference(double gamma_in, double rho2_in) {
  const Long gamma = gamma_in, rho2 = rho2_in, rho = std::sqrt(rho2), kappa = std::sqrt(1.0L - rho2);
  const Long log_z = log_cdf(gamma), hazard = std::exp(log_pdf(gamma) - log_z);
  // q has mean -rho hazard and variance <= 1: ±12 around it holds all its mass.
  const Long lo = -rho * hazard - 12.0L, hi = -rho * hazard + 12.0L, step = gamma / rho, width = 40.0L * kappa / rho;
  const Long edges[4] = {lo, std::clamp(step - width, lo, hi), std::clamp(step + width, lo, hi), hi};
  const int n = 20000;
  Long neg_entropy = 0.0L;  // ∫ q log q
  for (int piece = 0; piece < 3; ++piece) {
    const Long a = edges[piece], h = (edges[piece + 1] - a) / n;
    if (!(h > 0.0L)) continue;
    for (int i = 0; i <= n; ++i) {
      const Long s = a + h * i, log_q = log_pdf(s) + log_cdf((gamma - rho * s) / kappa) - log_z;
      const Long q = std::exp(log_q);
      if (q > 0.0L) neg_entropy += (i == 0 || i == n ? 1.0L : (i % 2 ? 4.0L : 2.0L)) * h / 3.0L * q * log_q;
    }
  }
  return 0.5L * std::log(2.0L * static_cast<Long>(M_PI) * static_cast<Long>(M_E)) + neg_entropy;
}

double phi(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2 * M_PI); }
double cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

}  // namespace

// The plugin's default rule (12 Gauss-Hermite nodes) over gamma in [-6, 8]
// and rho² in [1e-6, 1 - 1e-7]: within 1e-9 relative, or 1e-13 absolute
// where I ~ rho² is tiny (the rounding of R at |log Phi(gamma)| ~ 20 times
// hazard; the old Simpson rule of the cancelling form was 4e-8 off there,
// 8 % of I, and 4e-6 off at worst).
TEST(MaxValueInformation, MatchesADenseReference) {
  const acq::Quadrature rule = acq::gauss_hermite(12);
  double worst = 0.0, worst_absolute = 0.0;
  for (double gamma : {-6.0, -5.0, -4.0, -3.0, -2.0, -1.0, -0.5, 0.0, 0.5, 1.0, 2.0, 3.0, 4.0, 6.0, 8.0}) {
    for (double rho2 : {1e-6, 1e-4, 1e-2, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 0.999, 1 - 1e-5, 1 - 1e-7}) {
      const Long exact = dense_reference(gamma, rho2);
      const double error = std::abs(acq::max_value_information(gamma, rho2, rule) - static_cast<double>(exact));
      if (exact > 1e-6L) worst = std::max(worst, error / static_cast<double>(exact));
      worst_absolute = std::max(worst_absolute, error);
      EXPECT_LE(error, 1e-9 * static_cast<double>(exact) + 1e-13) << "gamma " << gamma << " rho2 " << rho2;
    }
  }
  std::printf("information, 12 nodes: worst relative error %.2g where I > 1e-6, worst absolute %.2g\n", worst, worst_absolute);
}

// Fewer nodes: still accurate, but visibly less so (so the test above would
// catch a rule that does not converge).
TEST(MaxValueInformation, FewNodesAreLessAccurate) {
  const double exact = static_cast<double>(dense_reference(-3.0, 0.9));
  const double err4 = std::abs(acq::max_value_information(-3.0, 0.9, acq::gauss_hermite(4)) - exact);
  const double err12 = std::abs(acq::max_value_information(-3.0, 0.9, acq::gauss_hermite(12)) - exact);
  EXPECT_GT(err4, 1e-7);
  EXPECT_LT(err12, 1e-3 * err4);
}

// R(t) = Phi log Phi / phi against long double, both tails included.
TEST(MaxValueInformation, CdfLogCdfOverPdfIsStable) {
  for (double t = -60.0; t <= 60.0; t += 0.37) {
    const Long lc = t > 0 ? std::log1p(-0.5L * std::erfc(static_cast<Long>(t) / std::sqrt(2.0L))) : log_cdf(t);
    const Long exact = lc * std::exp(lc - log_pdf(t));
    if (!std::isfinite(static_cast<double>(exact)) || exact == 0.0L) continue;  // long double's own range
    EXPECT_NEAR(acq::cdf_log_cdf_over_pdf(t), static_cast<double>(exact), 2e-14 * std::abs(static_cast<double>(exact)))
        << "t " << t;
  }
}

// The batched R (two points per SSE2 register) is the scalar one bit for
// bit, inside the table, past its edges and for pairs that straddle one.
TEST(MaxValueInformation, BatchedCdfLogCdfOverPdfIsTheScalarOne) {
  std::vector<double> t;
  for (double v = -45.0; v <= 45.0; v += 0.173) t.push_back(v);
  t.push_back(30.0);
  t.push_back(-30.0);
  std::vector<double> out(t.size());
  for (size_t n : {t.size(), t.size() - 1}) {  // even and odd counts
    acq::cdf_log_cdf_over_pdf(t.data(), n, out.data());
    for (size_t i = 0; i < n; ++i) EXPECT_EQ(out[i], acq::cdf_log_cdf_over_pdf(t[i])) << "t " << t[i];
  }
}

TEST(MaxValueInformation, Limits) {
  using mfal::plugins::acquisition::max_value_information;
  const acq::Quadrature rule = acq::gauss_hermite(12);
  EXPECT_EQ(max_value_information(0.7, 0.0, rule), 0.0);
  // rho = 1: Wang & Jegelka's closed form gamma phi / (2 Phi) - log Phi,
  // and rho² just below 1 reaches it continuously.
  for (double gamma : {-2.0, 0.0, 1.5}) {
    const double closed = gamma * phi(gamma) / (2 * cdf(gamma)) - std::log(cdf(gamma));
    EXPECT_NEAR(max_value_information(gamma, 1.0, rule), closed, 1e-12);
    EXPECT_NEAR(max_value_information(gamma, 1.0 - 1e-14, rule), closed, 1e-6);
  }
  // More correlation, more information; far above the sampled minimum, none.
  EXPECT_LT(max_value_information(0.2, 0.3, rule), max_value_information(0.2, 0.6, rule));
  EXPECT_EQ(max_value_information(45.0, 0.5, rule), 0.0);
  EXPECT_TRUE(std::isfinite(max_value_information(-45.0, 0.5, rule)));
}

// The slopes the local search climbs by: R' against central differences of
// R (in and beyond the table), dI/dgamma and dI/drho² against central
// differences of I (across the information's range, rho² up to 1 - 1e-7),
// and the value asked with slopes is the value asked without, bit for bit.
TEST(MaxValueInformation, SlopesMatchCentralDifferences) {
  using acq::cdf_log_cdf_over_pdf;
  using acq::cdf_log_cdf_over_pdf_slope;
  for (double t = -59.7; t < 60.0; t += 0.37) {
    const double h = 1e-5 * std::max(1.0, std::abs(t));
    const double fd = (cdf_log_cdf_over_pdf(t + h) - cdf_log_cdf_over_pdf(t - h)) / (2.0 * h);
    EXPECT_NEAR(cdf_log_cdf_over_pdf_slope(t), fd, 1e-7 * std::max(1.0, std::abs(fd))) << "t " << t;
  }
  const acq::Quadrature rule = acq::gauss_hermite(12);
  int checked = 0;
  for (double gamma : {-6.0, -3.1, -1.0, 0.0, 0.4, 2.0, 4.5, 8.0}) {
    for (double rho2 : {1e-6, 1e-3, 0.1, 0.5, 0.9, 0.999, 1.0 - 1e-7}) {
      double dg = -1.0, dr = -1.0;
      const double value = acq::max_value_information(gamma, rho2, rule, &dg, &dr);
      EXPECT_EQ(value, acq::max_value_information(gamma, rho2, rule));
      // Five-point stencil with a wide step: at rho² = 1e-6 the value (~1e-7)
      // carries ~1e-15 of rounding, which a 1e-5 step would turn into 1e-10
      // of the slope; here that floor is ~1e-12, the truncation ~h^4.
      const double hg = 1e-3;
      auto at = [&](double g) { return acq::max_value_information(g, rho2, rule); };
      const double fd_g =
          (8.0 * (at(gamma + hg) - at(gamma - hg)) - (at(gamma + 2 * hg) - at(gamma - 2 * hg))) / (12.0 * hg);
      const double hr = 1e-3 * std::min(rho2, 1.0 - rho2);
      const double fd_r = (acq::max_value_information(gamma, rho2 + hr, rule) -
                           acq::max_value_information(gamma, rho2 - hr, rule)) / (2.0 * hr);
      const double scale_g = std::max(std::abs(fd_g), std::abs(value)) + 1e-12;
      const double scale_r = std::max(std::abs(fd_r), std::abs(value) / std::min(rho2, 1.0 - rho2)) + 1e-12;
      EXPECT_NEAR(dg, fd_g, 1e-6 * scale_g + 1e-11) << "gamma " << gamma << " rho2 " << rho2;
      EXPECT_NEAR(dr, fd_r, 1e-5 * scale_r) << "gamma " << gamma << " rho2 " << rho2;
      checked += fd_g != 0.0 && fd_r != 0.0;
    }
  }
  EXPECT_GT(checked, 40);  // the grid is not all zeros
  double dg = 1.0, dr = 1.0;
  EXPECT_EQ(acq::max_value_information(0.3, 0.0, rule, &dg, &dr), 0.0);
  EXPECT_EQ(dg, 0.0);
  EXPECT_EQ(dr, 0.0);
  const double closed = acq::max_value_information(1.5, 1.0, rule, &dg, &dr);
  const double fd = (acq::max_value_information(1.5 + 1e-5, 1.0, rule) - acq::max_value_information(1.5 - 1e-5, 1.0, rule)) / 2e-5;
  EXPECT_NEAR(dg, fd, 1e-7 * std::abs(fd));
  EXPECT_GT(closed, 0.0);
  EXPECT_EQ(dr, 0.0);
}

// MES reports 0 without integrating once every gamma is past
// kNegligibleInformationGamma: the bound I <= gamma h / 2 - log Phi(gamma)
// holds for the computed information at every rho² (down to 1e-12) and
// gamma (6 ... 60), and at 6 it is far below the negligible 1e-6 nats.
TEST(MaxValueInformation, NegligiblePastTheGate) {
  const acq::Quadrature rule = acq::gauss_hermite(12);
  auto bound = [](double gamma) {
    const double log_cdf = std::log1p(-cdf(-gamma));
    return 0.5 * gamma * phi(gamma) / cdf(gamma) - log_cdf;
  };
  const double gate = acq::kNegligibleInformationGamma;
  EXPECT_LT(bound(gate), 0.05 * acq::kNegligibleNats);
  int positive = 0;
  for (double gamma = gate; gamma <= 60.0; gamma += 0.173) {
    EXPECT_LE(bound(gamma + 0.173), bound(gamma)) << "gamma " << gamma;  // decreasing
    for (double rho2 : {1e-12, 1e-8, 1e-4, 0.01, 0.3, 0.7, 0.99, 1.0 - 1e-9, 1.0}) {
      const double info = acq::max_value_information(gamma, rho2, rule);
      EXPECT_LE(info, bound(gamma) * (1.0 + 1e-9) + 1e-300) << "gamma " << gamma << " rho2 " << rho2;
      positive += info > 0.0;
    }
  }
  EXPECT_GT(positive, 100);  // the bound is tested on values, not on zeros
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

// The fit's median and interquartile range are those of P[f* > y] =
// Π Φ((mean_j - y)/sd_j) itself, to rounding: against quartiles found in
// long double by 200 bisection steps, at output scales 1e-6 ... 1e6, for
// the dominant and the many-candidate sets (Newton's method stops within
// 1e-14 sd of a root; the bisection it replaced within 1e-12).
namespace {

Long quartile_long(const std::vector<double> &mean, const std::vector<double> &sd, Long q) {
  Long lo = HUGE_VALL, hi = -HUGE_VALL;
  for (size_t j = 0; j < mean.size(); ++j) {
    lo = std::min(lo, static_cast<Long>(mean[j]) - 40.0L * sd[j]);
    hi = std::max(hi, static_cast<Long>(mean[j]) + 40.0L * sd[j]);
  }
  const Long target = std::log1p(-q);
  for (int it = 0; it < 200; ++it) {
    const Long mid = 0.5L * (lo + hi);
    Long s = 0.0L;
    for (size_t j = 0; j < mean.size(); ++j) {
      const Long z = (static_cast<Long>(mean[j]) - mid) / sd[j];
      s += z > 0 ? std::log1p(-0.5L * std::erfc(z / std::sqrt(2.0L))) : log_cdf(z);
    }
    (s > target ? lo : hi) = mid;
  }
  return 0.5L * (lo + hi);
}

}  // namespace

TEST(MinValueGumbel, MedianAndSpreadAreTheExactQuartilesAtEveryScale) {
  std::mt19937_64 rng(3);
  std::vector<double> many_mean(300), many_sd(300), dominant_mean(51, 8.0), dominant_sd(51, 1.0);
  dominant_mean[0] = 0.0;
  // A confident model's candidates: 20 near the minimum, 980 from 9 to 40 sd
  // above it, most of which the fit drops as negligible on its way down.
  std::vector<double> confident_mean(1000), confident_sd(1000);
  for (size_t j = 0; j < confident_mean.size(); ++j) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    confident_sd[j] = 0.05 + 0.1 * u;
    confident_mean[j] = j < 20 ? 0.2 * u : (9.0 + 31.0 * u) * confident_sd[j];
  }
  for (size_t j = 0; j < many_mean.size(); ++j) {
    many_mean[j] = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    many_sd[j] = 0.1 + 0.3 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  }
  for (const auto &[mean0, sd0] : {std::pair{many_mean, many_sd}, std::pair{dominant_mean, dominant_sd},
                                   std::pair{confident_mean, confident_sd}}) {
    for (int e = -6; e <= 6; e += 3) {
      const double s = std::pow(10.0, e);
      std::vector<double> mean = mean0, sd = sd0;
      for (size_t j = 0; j < mean.size(); ++j) mean[j] *= s, sd[j] *= s;
      const acq::MinGumbel g = acq::fit_min_gumbel(mean, sd);
      const Long y25 = quartile_long(mean, sd, 0.25L), y50 = quartile_long(mean, sd, 0.5L),
                 y75 = quartile_long(mean, sd, 0.75L), spread = y75 - y25;
      EXPECT_NEAR(g.quantile(0.5), static_cast<double>(y50), 1e-12 * static_cast<double>(spread)) << "scale 1e" << e;
      EXPECT_NEAR(g.quantile(0.75) - g.quantile(0.25), static_cast<double>(spread), 1e-12 * static_cast<double>(spread))
          << "scale 1e" << e;
    }
  }
}
