#include "frozen_update.hpp"

#include "gaussian.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace mfal::plugins::acquisition {

FrozenPmin::FrozenPmin(const PminResult &ep, const Eigen::VectorXd &mu, const Eigen::MatrixXd &sigma) {
  n_ = static_cast<int>(mu.size());
  factors_.reserve(static_cast<size_t>(n_));
  for (int k = 0; k < n_; ++k) {
    const MinSites &s = ep.sites[k];
    if (s.failed || !std::isfinite(s.log_z)) continue;
    Factor &f = factors_.emplace_back();
    f.k = k;
    f.log_z = s.log_z;
    for (int j = 0; j < n_ - 1; ++j)
      if (s.precision[j] != 0.0 || s.precision_mean[j] != 0.0) f.l.push_back(j < k ? j : j + 1);
    const int m = static_cast<int>(f.l.size());
    f.sqrt_p.resize(m);
    f.mp.resize(m);
    for (int i = 0; i < m; ++i) {
      const int j = f.l[i] < k ? f.l[i] : f.l[i] - 1;
      f.sqrt_p[i] = std::sqrt(s.precision[j]) / kSqrt2;
      f.mp[i] = s.precision_mean[j] / kSqrt2;
    }
    // R's live column i is sqrt_p[i] (e_l - e_k), two entries: G and R'b
    // element by element, O(m²) instead of two O(N m²) products.
    Eigen::MatrixXd g(m, m);
    for (int b = 0; b < m; ++b) {
      const int lb = f.l[b];
      for (int a = 0; a < m; ++a) {
        const int la = f.l[a];
        g(a, b) = f.sqrt_p[a] * f.sqrt_p[b] * ((sigma(la, lb) - sigma(la, k)) - (sigma(k, lb) - sigma(k, k)));
      }
    }
    g.diagonal().array() += 1.0;
    const Eigen::LLT<Eigen::MatrixXd> llt(g);
    f.w = Eigen::MatrixXd::Identity(m, m);
    llt.matrixL().solveInPlace(f.w);
    const Eigen::VectorXd b = mu + sigma * site_h_vector(s, n_);
    Eigen::VectorXd rb(m);
    for (int i = 0; i < m; ++i) rb[i] = f.sqrt_p[i] * (b[f.l[i]] - b[k]);
    f.r0 = f.w * rb;
  }
}

void FrozenPmin::update(const Eigen::VectorXd &c, Update &out) const {
  const int live = static_cast<int>(factors_.size());
  out.log_z.resize(live);
  out.h_c.resize(live);
  out.q.resize(live);
  out.s.resize(live);
  out.delta.resize(live);
  out.factor.resize(static_cast<size_t>(live));
  Eigen::VectorXd d, u, v;
  for (int i = 0; i < live; ++i) {
    const Factor &f = factors_[static_cast<size_t>(i)];
    const int m = static_cast<int>(f.l.size());
    d.resize(m);
    for (int j = 0; j < m; ++j) d[j] = c[f.l[static_cast<size_t>(j)]] - c[f.k];
    u = f.sqrt_p.cwiseProduct(d);
    const double hc = f.mp.dot(d);
    // W's upper triangle is 0; at these sizes (m < 500) the dense product
    // outruns Eigen's triangular one, so it is used whole.
    v.noalias() = f.w * u;
    const double s = v.squaredNorm();
    out.factor[static_cast<size_t>(i)] = f.k;
    out.log_z[i] = f.log_z;
    out.h_c[i] = hc;
    out.q[i] = v.dot(f.r0);
    out.s[i] = s;
    // δ > 0 whenever Sigma - cc' is positive semi-definite; guard rounding.
    out.delta[i] = std::max(1.0 - s, 1e-12);
  }
}

double FrozenPmin::Update::log_z_at(int i, double w) const {
  const double t = w - h_c[i];
  const double qs = q[i] + t * s[i];
  return log_z[i] + h_c[i] * w - 0.5 * h_c[i] * h_c[i] - t * q[i] - 0.5 * t * t * s[i] - 0.5 * qs * qs / delta[i] -
         0.5 * std::log(delta[i]);
}

}  // namespace mfal::plugins::acquisition
