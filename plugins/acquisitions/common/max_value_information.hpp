// The information one observation gives about the minimum value f* in
// max-value entropy search (Wang & Jegelka 2017, eq. 6; Takeno et al. 2020,
// sec. 3 for an observation correlated with the top level).
#pragma once

#include "quadrature.hpp"

#include <cstddef>

namespace mfal::plugins::acquisition {

// I = H[y] - H[y | f_top(x) >= f*] for y jointly Gaussian with f_top(x) with
// correlation rho (rho2 = rho², kappa = sqrt(1 - rho²)) and
// gamma = (mean_top - f*)/sd_top. Takeno et al. write it with the density
// q(s) = phi(s) Phi(g(s)) / Phi(gamma), g(s) = (gamma - rho s)/kappa, of y's
// standardised value under the truncation:
//   I = rho² gamma h / 2 - log Phi(gamma) + E_q[log Phi(g(s))],  h = phi/Phi(gamma),
// whose integral cancels log Phi(gamma) (both ~ -20 at gamma = -6 while I is
// small) and has its mass where q is, a narrow bump far from s = 0. With
// t = g(s), phi(s) phi(t) = phi(gamma) phi((t - gamma kappa)/rho), so
//   E_q[log Phi(g)] = kappa h E_w[R(gamma kappa + rho w)],  w ~ N(0, 1),
//   R(t) = Phi(t) log Phi(t) / phi(t) = log Phi(t) / (Mills ratio of -t)^-1,
// a smooth function (slope 1/2 far left, -1/t far right), so Gauss-Hermite
// with a dozen nodes reaches 1e-9. Subtracting R(gamma) = log Phi(gamma)/h
// inside the expectation removes the cancellation: every term is O(rho²)
// as rho -> 0,
//   I = rho² gamma h / 2 - rho²/(1 + kappa) log Phi(gamma)
//       + kappa h E_w[R(gamma kappa + rho w) - R(gamma)].
// rho² = 1 gives Wang & Jegelka's closed form. `rule` is gauss_hermite(n).
// With d_gamma and d_rho2 (both or neither) also dI/dgamma and dI/drho²,
// from h' = -h (gamma + h), d log Phi/dgamma = h and R' below (0 where I is
// held at 0 or rho² at 1); the value is the same either way.
double max_value_information(double gamma, double rho2, const Quadrature &rule, double *d_gamma = nullptr,
                             double *d_rho2 = nullptr);

// Where the information is negligible whatever rho² is: with s the
// standardised observation, I = H[phi] - H[q] = KL(q || phi) + rho² gamma h / 2
// (E_q[s²] = 1 - rho² gamma h), and KL(q || phi) = E_q[log P(trunc | s)] -
// log Phi(gamma) <= -log Phi(gamma), so I <= gamma h / 2 - log Phi(gamma) for
// every rho², which decreases for gamma > 1 and is 1.9e-8 nats at gamma = 6:
// fifty times under kNegligibleNats (negligible_information.hpp). An
// acquisition whose every gamma is >= this reports 0 without integrating,
// the 0 the integration would have given (tested on the formula above).
constexpr double kNegligibleInformationGamma = 6.0;

// R(t) = Phi(t) log Phi(t) / phi(t) for every t, within 2e-14 relative:
// a Chebyshev table on [-30, 30], the Mills ratio's series beyond.
double cdf_log_cdf_over_pdf(double t);
// dR/dt = 1 + log Phi(t) + t R(t): inside [-30, 30] the derivative of the
// table's interpolant (the exact slope of the R above), beyond from the formula.
double cdf_log_cdf_over_pdf_slope(double t);
// R at n points, out[i] = R(t[i]) bit for bit, two at a time in the lanes
// of an SSE2 register where there is one.
void cdf_log_cdf_over_pdf(const double *t, size_t n, double *out);

}  // namespace mfal::plugins::acquisition
