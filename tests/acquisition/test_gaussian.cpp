// The shared normal functions (plugins/acquisitions/common/gaussian.hpp)
// against long double references, both tails included: log Phi is used by
// entropy search's EP, the MES Gumbel fit and MES's information, where it
// must stay precise where Phi rounds to 1 (right) and where erfc underflows
// (left).
#include "gaussian.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace acq = mfal::plugins::acquisition;

namespace {

using Long = long double;
constexpr double kEpsilon = 0x1.0p-52;
const Long kRoot2 = std::sqrt(2.0L), kRoot2Pi = std::sqrt(2.0L * 3.141592653589793238462643383279502884L);

// log Phi(z), phi(z) and Phi(z) in long double (64-bit mantissa, exponent
// down to 1e-4951), far past the double function's switch to the Mills
// series at -30. Below z = -100 erfcl itself drifts by a few double ulps,
// so the references stop there.
Long log_cdf_long(Long z) {
  return z > 0.0L ? std::log1p(-0.5L * std::erfc(z / kRoot2)) : std::log(0.5L * std::erfc(-z / kRoot2));
}
Long pdf_long(Long z) { return std::exp(-0.5L * z * z) / kRoot2Pi; }
Long cdf_long(Long z) { return 0.5L * std::erfc(-z / kRoot2); }

double relative_error(double value, Long exact) { return static_cast<double>(std::abs((value - exact) / exact)); }

// What a double routine can reach: a few ulps plus its input's rounding
// (relative epsilon) times the condition number |z f'(z) / f(z)|. log Phi's
// is z phi / (Phi |log Phi|): about 2 far left, z² far right, where the
// argument of erfc(z / sqrt 2) carries its rounding into an e^(-z²/2).
double allowed(Long condition) { return kEpsilon * (4.0 + 2.0 * static_cast<double>(condition)); }
Long log_cdf_condition(Long z) { return std::abs(z * pdf_long(z) / (cdf_long(z) * log_cdf_long(z))); }

}  // namespace

// Every z from -100 to 37 (past 37, log Phi(z) = -Phi(-z) is subnormal in
// double): within its condition's bound. The rounded-Phi formula log(Phi(z))
// is 7 % off at z = 8 and loses every digit by z = 8.3, and the three-term
// series the header had below -30 was 2e-11 relative off at -30 (allowed
// there: 1.8e-15).
TEST(NormalLogCdf, MatchesLongDoubleOnBothTails) {
  double worst = 0.0, worst_at = 0.0;
  for (double z = -100.0; z <= 37.0; z += 0.0625) {
    const double error = relative_error(acq::normal_log_cdf(z), log_cdf_long(z)), bound = allowed(log_cdf_condition(z));
    if (error / bound > worst) worst = error / bound, worst_at = z;
    EXPECT_LE(error, bound) << "z " << z;
  }
  std::printf("log Phi: worst error %.2g of the allowed at z = %g\n", worst, worst_at);
}

// The old right branch and the old far-left series, for contrast: each
// fails the same bound, so the test above tells them apart.
TEST(NormalLogCdf, OldBranchesFailTheBound) {
  EXPECT_GT(relative_error(std::log(acq::normal_cdf(8.0)), log_cdf_long(8.0)), 0.05);
  const double z = -30.5, z2 = z * z;
  const double three_terms = acq::normal_log_pdf(z) - std::log(-z) + std::log(1.0 - 1.0 / z2 + 3.0 / (z2 * z2));
  EXPECT_GT(relative_error(three_terms, log_cdf_long(z)), 10.0 * allowed(log_cdf_condition(z)));
  EXPECT_LE(relative_error(acq::normal_log_cdf(z), log_cdf_long(z)), allowed(log_cdf_condition(z)));
}
// Both sides of each branch switch (0 and -30) agree to rounding, so the
// function has no step there.
TEST(NormalLogCdf, ContinuousAtTheBranchSwitches) {
  for (double edge : {0.0, -30.0}) {
    const double below = acq::normal_log_cdf(std::nextafter(edge, -1.0)), at = acq::normal_log_cdf(edge),
                 above = acq::normal_log_cdf(std::nextafter(edge, 1.0));
    EXPECT_LE(below, at);
    EXPECT_LE(at, above);
    EXPECT_NEAR(below, above, 1e-15 * std::abs(at)) << "edge " << edge;
  }
}

// Far out, where long double's erfc underflows too: finite, increasing, and
// the leading asymptotics log phi(z) - log(-z) to the series' O(1/z²).
TEST(NormalLogCdf, FarLeftFollowsTheAsymptote) {
  double previous = -HUGE_VAL;
  for (double z : {-1e150, -1e10, -1e6, -1e4, -1e3, -300.0, -150.0}) {
    const double v = acq::normal_log_cdf(z);
    ASSERT_TRUE(std::isfinite(v)) << "z " << z;
    EXPECT_GT(v, previous);
    previous = v;
    const double leading = acq::normal_log_pdf(z) - std::log(-z);
    EXPECT_NEAR(v, leading, 1.01 / (z * z) + 4e-16 * std::abs(leading)) << "z " << z;
  }
}

// The hazard phi/Phi against the long double ratio, over the same range:
// within the rounding its exp carries from the logs of phi and Phi (each
// about z²/2 epsilon; Phi's condition |z| phi/Phi is about z² on the left)
// above -30, within a few ulps below, where it is 1/Mills. The difference
// of logs it took there before is 1e-4 off at -1e6.
TEST(NormalHazard, MatchesLongDoubleOnBothTails) {
  double worst = 0.0, worst_at = 0.0;
  for (double z = -100.0; z <= 37.0; z += 0.0625) {
    const Long zl = z, exact = pdf_long(zl) / cdf_long(zl);
    const double error = relative_error(acq::normal_hazard(z), exact);
    const double bound = z < -30.0 ? allowed(1.0L) : allowed(0.5L * zl * zl + std::abs(zl * exact) + 1.0L);
    if (error / bound > worst) worst = error / bound, worst_at = z;
    EXPECT_LE(error, bound) << "z " << z;
  }
  std::printf("hazard: worst error %.2g of the allowed at z = %g\n", worst, worst_at);
  for (double z : {-1e6, -1e3})
    EXPECT_NEAR(acq::normal_hazard(z) / -z, 1.0 + 1.0 / (z * z), 3.0 / (z * z * z * z) + 3e-16) << "z " << z;
  const double z = -1e6;  // the old way
  EXPECT_GT(std::abs(std::exp(acq::normal_log_pdf(z) - acq::normal_log_cdf(z)) / -z - 1.0), 1e-8);
}
