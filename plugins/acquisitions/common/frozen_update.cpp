#include "frozen_update.hpp"

#include "gaussian.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace mfal::plugins::acquisition {

namespace {

using Packet = Eigen::internal::packet_traits<double>::type;
constexpr Eigen::Index kLanes = Eigen::internal::packet_traits<double>::size;
constexpr Eigen::Index kRows = 4 * kLanes;  // rows per block of the product below

// Rows rounded up to whole blocks.
Eigen::Index padded(Eigen::Index m) { return (m + kRows - 1) / kRows * kRows; }

// s = |W u|² and q = (W u)'r0 for the lower-triangular m × m W, stored
// column-major with zero rows padding it to whole blocks (r0 padded alike):
// its upper triangle and padding are exactly 0, so the entries past a row's
// diagonal add exact zeros. A block of rows at a time, their sums
// held in SIMD registers (Eigen's packets) across the columns, so W is read
// once and W u never stored; about half the multiply-adds of the dense
// product.
void lower_product_norms(const Eigen::MatrixXd &w, const double *u, const double *r0, double &s, double &q) {
  using Eigen::internal::padd;
  using Eigen::internal::pset1;
  // sum[r] += rows r·kLanes … of the column times its u.
  auto add_column = [](Packet (&sum)[4], const double *column, double weight) {
    const Packet x = pset1<Packet>(weight);
    for (int r = 0; r < 4; ++r) sum[r] = Eigen::internal::pmadd(Eigen::internal::ploadu<Packet>(column + r * kLanes), x, sum[r]);
  };
  const Eigen::Index m = w.cols();
  s = 0.0;
  q = 0.0;
  for (Eigen::Index i0 = 0; i0 < m; i0 += kRows) {
    const Eigen::Index columns = std::min(i0 + kRows, m);
    // Even and odd columns into separate sums (eight independent chains, so
    // the adds' latency does not bound the loop), added at the end.
    Packet even[4], odd[4];
    for (int r = 0; r < 4; ++r) even[r] = odd[r] = pset1<Packet>(0.0);
    Eigen::Index j = 0;
    for (; j + 1 < columns; j += 2) {
      add_column(even, &w(i0, j), u[j]);
      add_column(odd, &w(i0, j + 1), u[j + 1]);
    }
    if (j < columns) add_column(even, &w(i0, j), u[j]);
    double acc[kRows];
    for (int r = 0; r < 4; ++r) Eigen::internal::pstoreu(acc + r * kLanes, padd(even[r], odd[r]));
    for (Eigen::Index r = 0; r < kRows; ++r) {
      s += acc[r] * acc[r];
      q += acc[r] * r0[i0 + r];
    }
  }
}

}  // namespace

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
    Eigen::MatrixXd w = Eigen::MatrixXd::Identity(m, m);
    llt.matrixL().solveInPlace(w);
    f.w = Eigen::MatrixXd::Zero(padded(m), m);
    f.w.topRows(m) = w;
    const Eigen::VectorXd b = mu + sigma * site_h_vector(s, n_);
    Eigen::VectorXd rb(m);
    for (int i = 0; i < m; ++i) rb[i] = f.sqrt_p[i] * (b[f.l[i]] - b[k]);
    f.r0 = Eigen::VectorXd::Zero(padded(m));
    f.r0.head(m) = w * rb;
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
  Eigen::VectorXd d, u;
  for (int i = 0; i < live; ++i) {
    const Factor &f = factors_[static_cast<size_t>(i)];
    const int m = static_cast<int>(f.l.size());
    d.resize(m);
    for (int j = 0; j < m; ++j) d[j] = c[f.l[static_cast<size_t>(j)]] - c[f.k];
    u = f.sqrt_p.cwiseProduct(d);
    const double hc = f.mp.dot(d);
    double s, q;
    lower_product_norms(f.w, u.data(), f.r0.data(), s, q);
    out.factor[static_cast<size_t>(i)] = f.k;
    out.log_z[i] = f.log_z;
    out.h_c[i] = hc;
    out.q[i] = q;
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
