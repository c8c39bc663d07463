// Standard normal density, distribution and their logs, stable in the tails,
// and expected improvement for minimisation. Header-only; used by every
// acquisition in this folder.
#pragma once

#include <cmath>
#include <initializer_list>

namespace mfal::plugins::acquisition {

constexpr double kSqrt2 = 1.41421356237309504880;
constexpr double kLogSqrt2Pi = 0.91893853320467274178;  // log sqrt(2 pi)

inline double normal_log_pdf(double z) { return -0.5 * z * z - kLogSqrt2Pi; }
inline double normal_pdf(double z) { return std::exp(normal_log_pdf(z)); }
inline double normal_cdf(double z) { return 0.5 * std::erfc(-z / kSqrt2); }

// The Mills ratio Phi(-u)/phi(u) for u >= 30 by its asymptotic series
// (Abramowitz & Stegun 26.2.12) to u^-14: the remainder is 5e-18 relative
// at u = 30.
inline double normal_mills_ratio_far(double u) {
  const double v = 1.0 / (u * u);
  double series = -135135.0;
  for (double c : {10395.0, -945.0, 105.0, -15.0, 3.0, -1.0, 1.0}) series = c + v * series;
  return series / u;
}

// log Phi(z) to full relative precision everywhere: by log1p on the right,
// where Phi rounds to 1 (log Phi(8) = -6.2e-16 would come out 7 % off from
// log of the rounded Phi), and by the Mills ratio far left, where erfc
// heads for underflow (it is accurate down to z ~ -37).
inline double normal_log_cdf(double z) {
  if (z > 0.0) return std::log1p(-normal_cdf(-z));
  if (z >= -30.0) return std::log(normal_cdf(z));
  return normal_log_pdf(z) + std::log(normal_mills_ratio_far(-z));
}

// log Phi(z) and the hazard phi(z)/Phi(z) from one erfc. The hazard is
// exp(log phi - log Phi) down to -30, which carries the rounding of the two
// logs (about z² epsilon relative, as phi itself does), and the inverse
// Mills ratio below, where that difference of two ~ -z²/2 terms would lose
// their digits (1e-4 relative at -1e6).
struct NormalTail {
  double log_cdf, hazard;
};
inline NormalTail normal_tail(double z) {
  const double log_cdf = normal_log_cdf(z);
  return {log_cdf, z >= -30.0 ? std::exp(normal_log_pdf(z) - log_cdf) : 1.0 / normal_mills_ratio_far(-z)};
}
inline double normal_hazard(double z) { return normal_tail(z).hazard; }

// Expected improvement below `best` of N(mean, sd^2) (Jones et al. 1998):
// EI = (best - mean) Phi(z) + sd phi(z), z = (best - mean) / sd. Also
// returns dEI/dmean = -Phi(z) and dEI/dsd = phi(z) when asked.
inline double expected_improvement(double mean, double sd, double best, double *d_mean = nullptr,
                                   double *d_sd = nullptr) {
  if (!(sd > 0.0)) {
    if (d_mean) *d_mean = mean < best ? -1.0 : 0.0;
    if (d_sd) *d_sd = 0.0;
    return mean < best ? best - mean : 0.0;
  }
  const double z = (best - mean) / sd;
  const double cdf = normal_cdf(z), pdf = normal_pdf(z);
  if (d_mean) *d_mean = -cdf;
  if (d_sd) *d_sd = pdf;
  return (best - mean) * cdf + sd * pdf;
}

}  // namespace mfal::plugins::acquisition
