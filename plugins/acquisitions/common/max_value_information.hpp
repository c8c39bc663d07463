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
double max_value_information(double gamma, double rho2, const Quadrature &rule);

// R(t) = Phi(t) log Phi(t) / phi(t) for every t, within 2e-14 relative:
// a Chebyshev table on [-30, 30], the Mills ratio's series beyond.
double cdf_log_cdf_over_pdf(double t);
// R at n points, out[i] = R(t[i]) bit for bit, two at a time in the lanes
// of an SSE2 register where there is one.
void cdf_log_cdf_over_pdf(const double *t, size_t n, double *out);

}  // namespace mfal::plugins::acquisition
