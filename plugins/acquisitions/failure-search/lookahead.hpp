// The two quantities the failure-search acquisition is made of, for one
// point x with the top level's latent robustness f_T(x) ~ N(mean, sd^2):
//
//   failure_probability: P(f_T(x) < 0) = Phi(-mean / sd), what a top-level
//     evaluation at x is worth in expected confirmed counterexamples;
//   probe_then_confirm: a one-step lookahead through a lower level. Observing
//     y_l(x) moves the top-level mean by beta z (z ~ N(0, 1), beta =
//     |cov(f_T(x), y_l(x))| / sd(y_l(x))) and leaves sd_post^2 = sd^2 -
//     beta^2; the top level then follows iff the updated failure probability
//     Phi(-(mean + beta z) / sd_post) is at least `threshold`. Returns the
//     expected confirmed counterexamples of that plan (reward) and how often
//     the top-level evaluation follows (go), so its cost is c_l + c_T go.
//
// Both are invariant under y -> a y (a > 0): only mean / sd and beta / sd
// enter. Header-only; pure functions.
#pragma once

#include "gaussian.hpp"

#include <algorithm>
#include <cmath>

namespace mfal::plugins::failure_search {

using mfal::plugins::acquisition::normal_cdf;
using mfal::plugins::acquisition::normal_pdf;

inline double failure_probability(double mean, double sd) {
  if (!(sd > 0.0)) return mean < 0.0 ? 1.0 : 0.0;
  return normal_cdf(-mean / sd);
}

// z with Phi(z) = p, by bisection (only called at creation).
inline double normal_quantile(double p) {
  double lo = -40.0, hi = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (normal_cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct ProbeOutcome {
  double reward = 0.0;  // expected confirmed counterexamples of probe + conditional confirmation
  double go = 0.0;      // probability that the confirmation follows
};

// Composite Simpson rule of f on [a, b] with n (even) intervals.
template <class F>
double simpson(const F &f, double a, double b, int n) {
  if (!(b > a)) return 0.0;
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

// threshold_quantile: Phi^{-1}(threshold), threshold in [0.5, 1).
inline ProbeOutcome probe_then_confirm(double mean, double sd, double beta, double threshold,
                                       double threshold_quantile, int intervals) {
  ProbeOutcome out;
  beta = std::min(std::abs(beta), sd);
  const double sd_post = std::sqrt(std::max(sd * sd - beta * beta, 0.0));
  if (!(beta > 1e-12 * sd)) {  // the probe tells nothing about the top level here
    const double p = failure_probability(mean, sd);
    if (p >= threshold) out = {p, 1.0};
    return out;
  }
  // Confirm iff mean + beta z <= -sd_post q, i.e. z <= a.
  const double a = (-mean - sd_post * threshold_quantile) / beta;
  out.go = normal_cdf(a);
  if (!(sd_post > 0.0)) {  // the probe decides the sign: every confirmation fails
    out.reward = out.go;
    return out;
  }
  // reward = int_{-inf}^{a} phi(z) Phi(-(mean + beta z) / sd_post) dz. The
  // second factor steps from 1 to 0 over a width sd_post / beta around
  // a + q sd_post / beta, so the piece next to a gets its own rule.
  constexpr double kTail = 9.0;  // phi beyond 9 sd: below 1e-18
  const double hi = std::min(a, kTail), lo = -kTail;
  if (!(hi > lo)) return out;
  const double layer = std::max(lo, hi - 8.0 * sd_post / beta);
  const auto f = [&](double z) { return normal_pdf(z) * normal_cdf(-(mean + beta * z) / sd_post); };
  out.reward = simpson(f, lo, layer, intervals) + simpson(f, layer, hi, intervals);
  out.reward = std::min(out.reward, out.go);
  return out;
}

}  // namespace mfal::plugins::failure_search
