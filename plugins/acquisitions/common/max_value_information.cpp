#include "max_value_information.hpp"

#include "gaussian.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <cmath>

namespace mfal::plugins::acquisition {

namespace {

// R on [-30, 30]: a Chebyshev interpolant of degree 11 on each unit piece,
// built once from values computed in long double (the double formula
// log Phi exp(log Phi - log phi) rounds to 1e-13 relative near t = -30,
// where both logs are ~ -450). 60 x 12 coefficients, 5.8 KB; R is analytic
// and the interpolant reaches long double's values to a few ulps.
constexpr int kPieces = 60, kCoefficients = 12;
constexpr double kTableEdge = 30.0;

long double cdf_log_cdf_over_pdf_long(long double t) {
  const long double root2 = std::sqrt(2.0L);
  const long double log_cdf = t > 0.0L ? std::log1p(-0.5L * std::erfc(t / root2)) : std::log(0.5L * std::erfc(-t / root2));
  const long double log_pdf = -0.5L * t * t - 0.5L * std::log(2.0L * 3.141592653589793238462643383279502884L);
  return log_cdf * std::exp(log_cdf - log_pdf);
}

struct ChebyshevTable {
  double c[kPieces][kCoefficients];
  double slope[kPieces][kCoefficients];  // the series of dR/dx on each piece (x in [-1, 1]; dt = dx / 2)
  ChebyshevTable() {
    const long double pi = 3.141592653589793238462643383279502884L;
    long double f[kCoefficients];
    for (int p = 0; p < kPieces; ++p) {
      for (int k = 0; k < kCoefficients; ++k) {
        const long double x = std::cos(pi * (k + 0.5L) / kCoefficients);
        f[k] = cdf_log_cdf_over_pdf_long(-kTableEdge + p + 0.5L * (x + 1.0L));
      }
      for (int j = 0; j < kCoefficients; ++j) {
        long double sum = 0.0L;
        for (int k = 0; k < kCoefficients; ++k) sum += f[k] * std::cos(pi * j * (k + 0.5L) / kCoefficients);
        c[p][j] = static_cast<double>((j == 0 ? 1.0L : 2.0L) * sum / kCoefficients);
      }
      // The derivative's coefficients: d_{N-1} = 0, d_{j-1} = d_{j+1} + 2 j c_j,
      // with d_0 halved (T_j' = j U_{j-1}, written back in T_k).
      long double d[kCoefficients + 1] = {};
      for (int j = kCoefficients - 1; j >= 1; --j) d[j - 1] = d[j + 1] + 2.0L * j * c[p][j];
      d[0] *= 0.5L;
      for (int j = 0; j < kCoefficients; ++j) slope[p][j] = static_cast<double>(d[j]);
    }
  }
};

const ChebyshevTable &chebyshev_table() {
  static const ChebyshevTable table;
  return table;
}

// The first `terms` coefficients of a series of the table at t (|t| <=
// kTableEdge), on t's piece by Clenshaw's recurrence.
double table_series(const double (*series)[kCoefficients], int terms, double t) {
  const double shifted = t + kTableEdge;
  const int piece = std::min(static_cast<int>(shifted), kPieces - 1);
  const double x = 2.0 * (shifted - piece) - 1.0;
  const double *c = series[piece];
  double b1 = 0.0, b2 = 0.0;
  for (int j = terms - 1; j >= 1; --j) {
    const double b = 2.0 * x * b1 - b2 + c[j];
    b2 = b1;
    b1 = b;
  }
  return x * b1 - b2 + c[0];
}

}  // namespace

// Past |t| = 30 from the Mills ratio m = Phi(-|t|)/phi(t): on the right
// Phi ~ 1 and log Phi ~ -Phi(-t), so R = -m; on the left R = m log(phi m).
double cdf_log_cdf_over_pdf(double t) {
  if (t > kTableEdge) return -normal_mills_ratio_far(t);
  if (t < -kTableEdge) {
    const double m = normal_mills_ratio_far(-t);
    return m * (normal_log_pdf(t) + std::log(m));
  }
  return table_series(chebyshev_table().c, kCoefficients, t);
}

// dR/dt = 1 + log Phi(t) + t R(t) (from phi' = -t phi); inside the table the
// derivative of the interpolant itself, so it is the slope of the R above.
double cdf_log_cdf_over_pdf_slope(double t) {
  if (t > kTableEdge || t < -kTableEdge) return 1.0 + normal_log_cdf(t) + t * cdf_log_cdf_over_pdf(t);
  return 2.0 * table_series(chebyshev_table().slope, kCoefficients - 1, t);  // dx/dt = 2
}

namespace {

// R at two points of the table at once, in the two lanes of an SSE2
// register: the same operations per lane as the scalar recurrence, so the
// same bits, in half the instructions (Clenshaw's chain is serial per
// point; two chains share each instruction). Without SSE2, one after the
// other.
void cdf_log_cdf_over_pdf_2(double t0, double t1, double &r0, double &r1) {
#if defined(__SSE2__)
  const bool both_in_table = std::abs(t0) <= kTableEdge && std::abs(t1) <= kTableEdge;
#else
  const bool both_in_table = false;
#endif
  if (!both_in_table) {
    r0 = cdf_log_cdf_over_pdf(t0);
    r1 = cdf_log_cdf_over_pdf(t1);
    return;
  }
#if defined(__SSE2__)
  const double s0 = t0 + kTableEdge, s1 = t1 + kTableEdge;
  const int p0 = std::min(static_cast<int>(s0), kPieces - 1), p1 = std::min(static_cast<int>(s1), kPieces - 1);
  const double *c0 = chebyshev_table().c[p0], *c1 = chebyshev_table().c[p1];
  const __m128d x = _mm_set_pd(2.0 * (s1 - p1) - 1.0, 2.0 * (s0 - p0) - 1.0), two_x = _mm_mul_pd(_mm_set1_pd(2.0), x);
  __m128d b1 = _mm_setzero_pd(), b2 = _mm_setzero_pd();
  for (int j = kCoefficients - 1; j >= 1; --j) {
    const __m128d b = _mm_add_pd(_mm_sub_pd(_mm_mul_pd(two_x, b1), b2), _mm_set_pd(c1[j], c0[j]));
    b2 = b1;
    b1 = b;
  }
  alignas(16) double out[2];
  _mm_store_pd(out, _mm_add_pd(_mm_sub_pd(_mm_mul_pd(x, b1), b2), _mm_set_pd(c1[0], c0[0])));
  r0 = out[0];
  r1 = out[1];
#endif
}

}  // namespace

void cdf_log_cdf_over_pdf(const double *t, size_t n, double *out) {
  size_t i = 0;
  for (; i + 1 < n; i += 2) cdf_log_cdf_over_pdf_2(t[i], t[i + 1], out[i], out[i + 1]);
  if (i < n) out[i] = cdf_log_cdf_over_pdf(t[i]);
}

double max_value_information(double gamma, double rho2, const Quadrature &rule, double *d_gamma, double *d_rho2) {
  const bool slopes = d_gamma && d_rho2;
  if (slopes) *d_gamma = *d_rho2 = 0.0;
  if (rho2 < 1e-12) return 0.0;  // y independent of f_top(x): no information
  const auto [log_cdf, hazard] = normal_tail(gamma);
  const double closed = 0.5 * rho2 * gamma * hazard;
  const double d_hazard = -hazard * (gamma + hazard);  // h' = -h (gamma + h)
  if (rho2 >= 1.0) {
    if (slopes) *d_gamma = 0.5 * rho2 * (hazard + gamma * d_hazard) - hazard;  // rho2 held at 1: no rho2 slope
    return closed - log_cdf;
  }
  const double rho = std::sqrt(rho2), kappa = std::sqrt(1.0 - rho2);
  const double r_gamma = cdf_log_cdf_over_pdf(gamma);  // log_cdf / hazard, finite where hazard underflows
  // R at the nodes a chunk at a time, then summed in the nodes' order.
  constexpr size_t kChunk = 16;
  double t[kChunk], r[kChunk], expectation = 0.0;
  for (size_t first = 0; first < rule.nodes.size(); first += kChunk) {
    const size_t count = std::min(kChunk, rule.nodes.size() - first);
    for (size_t k = 0; k < count; ++k) t[k] = gamma * kappa + rho * rule.nodes[first + k];
    cdf_log_cdf_over_pdf(t, count, r);
    for (size_t k = 0; k < count; ++k) expectation += rule.weights[first + k] * (r[k] - r_gamma);
  }
  if (slopes) {
    // With t_k = gamma kappa + rho s_k, dt_k/dgamma = kappa and
    // dt_k/drho2 = -gamma/(2 kappa) + s_k/(2 rho); E = sum w_k (R(t_k) - R(gamma)).
    double a = 0.0, b = 0.0, w = 0.0;  // sum w R'(t), sum w R'(t) s, sum w
    for (size_t k = 0; k < rule.nodes.size(); ++k) {
      const double slope = rule.weights[k] * cdf_log_cdf_over_pdf_slope(gamma * kappa + rho * rule.nodes[k]);
      a += slope;
      b += slope * rule.nodes[k];
      w += rule.weights[k];
    }
    const double de_gamma = kappa * a - w * cdf_log_cdf_over_pdf_slope(gamma);
    const double de_rho2 = -gamma / (2.0 * kappa) * a + b / (2.0 * rho);
    const double shrink = (1.0 + kappa + rho2 / (2.0 * kappa)) / ((1.0 + kappa) * (1.0 + kappa));  // d/drho2 rho2/(1+kappa)
    *d_gamma = 0.5 * rho2 * (hazard + gamma * d_hazard) - rho2 / (1.0 + kappa) * hazard +
               kappa * (d_hazard * expectation + hazard * de_gamma);
    *d_rho2 = 0.5 * gamma * hazard - shrink * log_cdf + hazard * (kappa * de_rho2 - expectation / (2.0 * kappa));
  }
  return closed - rho2 / (1.0 + kappa) * log_cdf + kappa * hazard * expectation;
}

}  // namespace mfal::plugins::acquisition
