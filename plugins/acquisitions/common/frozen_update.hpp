// p_min after one hypothetical observation, with the EP sites frozen.
//
// Observing y at (x, level) moves the joint Gaussian of the representer
// values by a rank-one update (R&W 2006, eq. 2.19 applied to the posterior):
//   mu' = mu + c w,  Sigma' = Sigma - c c',
//   c = cov(f(R), f(x, level)) / sqrt(var(x, level) + noise(level)),
//   w = (y - mean(x, level)) / sqrt(var + noise) ~ N(0, 1)  (the innovation).
// Keeping each factor's EP sites fixed (Hennig & Schuler 2012 expand log p_min
// to second order in the mean and first order in the covariance around
// them), log Z_k(mu', Sigma') of ep_pmin.hpp is exact in closed form; with
// G = I + R'ΣR, u = R'c, a = G⁻¹u, δ = 1 - u'a, g0 = G⁻¹R'(mu + Σh),
// q = u'g0, s = u'a, ĥ = h'c and t = w - ĥ (matrix determinant lemma and
// Sherman-Morrison on G - uu'):
//   log Z_k(w) = log Z_k + ĥ w - ĥ²/2 - t q - t² s/2 - (q + t s)²/(2δ) - ½ log δ.
// Per factor, only its live sites enter: a site EP removed (precision and
// mean both 0) has a zero column in R, so G is the identity there and it
// adds nothing to any term; and a failed factor (P[f_k = min] negligible)
// has no update at all, so it is left out of Update (its p_min is 0 at
// every innovation). With G = L L' over the m live sites and W = L⁻¹
// precomputed, v = W u gives s = |v|² (≥ 0 by construction) and
// q = v'(W R'b): one m × m product per factor and candidate, and every
// innovation after it O(N).
#pragma once

#include "ep_pmin.hpp"

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace mfal::plugins::acquisition {

class FrozenPmin {
 public:
  FrozenPmin() = default;
  FrozenPmin(const PminResult &ep, const Eigen::VectorXd &mu, const Eigen::MatrixXd &sigma);

  int size() const { return n_; }  // N, the representers

  // Per-candidate coefficients of log Z_k(w), one entry per factor that
  // did not fail: entry i is factor k = factor[i].
  struct Update {
    Eigen::VectorXd log_z, h_c, q, s, delta;
    std::vector<int> factor;
    int size() const { return static_cast<int>(log_z.size()); }
    bool active(int i) const { return std::isfinite(log_z[i]); }
    // log Z of entry i at innovation w (not normalised over the factors).
    double log_z_at(int i, double w) const;
  };
  // c: N values (see above).
  void update(const Eigen::VectorXd &c, Update &out) const;

 private:
  // A factor that did not fail, over its m live sites j (representer l_j).
  struct Factor {
    int k = 0;
    double log_z = 0;
    std::vector<int> l;          // m
    Eigen::VectorXd sqrt_p, mp;  // m each, both divided by √2 (c_l's norm)
    Eigen::MatrixXd w;           // m × m, lower triangle: L⁻¹, then zero rows to a whole SIMD block
    Eigen::VectorXd r0;          // m: W R'b, b = mu + Σh, then zeros as w
  };
  int n_ = 0;
  std::vector<Factor> factors_;
};

}  // namespace mfal::plugins::acquisition
