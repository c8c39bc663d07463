#include "model/sparse_gp.hpp"

#include "model/cholesky.hpp"
#include "model/model_data.hpp"
#include "model/pivoted_cholesky.hpp"

#include <mfal/cpp/errors.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace mfal::model {

namespace {
constexpr size_t kChunk = 64;  // points per block in the batched predictions
constexpr double kLog2Pi = 1.8378770664093454836;
}  // namespace

SparseGp::SparseGp(size_t dim, uint32_t num_levels, KernelType kernel, SparseOptions options)
    : dim_(dim), num_levels_(num_levels), kernel_type_(kernel), options_(options),
      covariance_(std::make_shared<Ar1Covariance>(Ar1Hyperparameters(kernel, dim, num_levels))),
      x_(0, static_cast<Eigen::Index>(dim)), z_(0, static_cast<Eigen::Index>(dim)) {
  if (dim == 0) throw sdk::InvalidArgument("model: dimension must be positive");
  if (options.max_inducing == 0) throw sdk::InvalidArgument("sparse model: at least one inducing point is needed");
}

void SparseGp::observation(size_t i, double *x, uint32_t &level, double &y) const {
  read_observation(x_, levels_, y_, i, x, level, y);
}

double SparseGp::noise_variance(uint32_t level) const {
  return noise_in_output_units(hyperparameters(), level, y_std_);
}

void SparseGp::set_hyperparameters(const Ar1Hyperparameters &params) {
  if (params.num_levels() != num_levels_ || params.dim() != dim_ || params.kernels.front().type() != kernel_type_)
    throw sdk::InvalidArgument("model: hyperparameters do not match the model's dimension, levels or kernel");
  covariance_ = std::make_shared<Ar1Covariance>(params);
  build();
}

void SparseGp::set_data(const RowMatrix &x, const std::vector<uint32_t> &levels, const Eigen::VectorXd &y) {
  check_data(x, levels, y, dim_, num_levels_);
  output_scale(y);  // throws before anything changes
  x_ = x;
  levels_ = levels;
  y_ = y;
  build();
}

void SparseGp::build() {
  const Eigen::Index n = y_.size();
  const OutputScale scale = output_scale(y_);
  y_mean_ = scale.mean;
  y_std_ = scale.sd;
  inducing_.clear();
  z_.resize(0, static_cast<Eigen::Index>(dim_));
  z_levels_.clear();
  luu_.resize(0, 0);
  g_ = GrownFactor();
  residual_.resize(0);
  b_mat_.resize(0, 0);
  lb_.resize(0, 0);
  w_.resize(0);
  bound_ = 0.0;
  if (n == 0) return;
  const Ar1Covariance &cov = *covariance_;

  Eigen::VectorXd diag(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double *xi = x_.row(i).data();
    diag[i] = cov(xi, levels_[static_cast<size_t>(i)], xi, levels_[static_cast<size_t>(i)]);
  }
  // The lowest top-level observations first (stable: ties by row).
  const uint32_t top = num_levels_ - 1;
  std::vector<size_t> lowest;
  for (size_t i = 0; i < levels_.size(); ++i)
    if (levels_[i] == top) lowest.push_back(i);
  std::stable_sort(lowest.begin(), lowest.end(),
                   [&](size_t a, size_t b) { return y_[static_cast<Eigen::Index>(a)] < y_[static_cast<Eigen::Index>(b)]; });
  lowest.resize(std::min(lowest.size(), options_.lowest_first));
  const auto column = [&](size_t p, double *out) {
    cov.against(x_.row(static_cast<Eigen::Index>(p)).data(), &levels_[p], 1, x_.data(), levels_.data(),
                static_cast<size_t>(n), out);
  };
  prior_max_ = diag.maxCoeff();
  PartialCholesky pc = pivoted_cholesky(diag, column, options_.max_inducing, tolerance(), lowest);
  inducing_ = pc.pivots;
  const Eigen::Index m = static_cast<Eigen::Index>(inducing_.size());
  z_.resize(m, static_cast<Eigen::Index>(dim_));
  luu_.resize(m, m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const auto row = static_cast<Eigen::Index>(inducing_[static_cast<size_t>(j)]);
    z_.row(j) = x_.row(row);
    z_levels_.push_back(levels_[static_cast<size_t>(row)]);
    luu_.row(j) = pc.g.row(row);
  }
  luu_.triangularView<Eigen::StrictlyUpper>().setZero();
  g_ = GrownFactor(std::move(pc.g));
  residual_ = std::move(pc.residual);
  Eigen::VectorXd inv_noise(n);
  for (Eigen::Index i = 0; i < n; ++i) inv_noise[i] = 1.0 / hyperparameters().noise[levels_[static_cast<size_t>(i)]];
  const Eigen::MatrixXd scaled = inv_noise.cwiseSqrt().asDiagonal() * g_.base();
  b_mat_ = Eigen::MatrixXd::Identity(m, m);
  b_mat_.selfadjointView<Eigen::Lower>().rankUpdate(scaled.transpose(), 1.0);
  b_mat_.triangularView<Eigen::StrictlyUpper>() = b_mat_.transpose();
  solve();
}

double SparseGp::tolerance() const {
  // What is left unexplained must also be far below the smallest noise: the
  // noise floor is low (1e-11 of the variance), and a residual above it
  // would dominate the bound and the predictions near the data.
  const auto &noise = hyperparameters().noise;
  const double least_noise = *std::min_element(noise.begin(), noise.end());
  return std::min(options_.relative_tolerance * prior_max_, 1e-2 * least_noise);
}

void SparseGp::solve() {
  const Eigen::Index n = y_.size();
  const Eigen::VectorXd yn = (y_.array() - y_mean_) / y_std_;
  // G = K_fu L_uu⁻ᵀ = Vᵀ; B = I + Gᵀ Λ⁻¹ G, b = Gᵀ Λ⁻¹ y.
  Eigen::VectorXd inv_noise(n);
  for (Eigen::Index i = 0; i < n; ++i) inv_noise[i] = 1.0 / hyperparameters().noise[levels_[static_cast<size_t>(i)]];
  robust_cholesky(b_mat_, lb_);
  const Eigen::VectorXd b = g_.transpose_times(inv_noise.cwiseProduct(yn));
  Eigen::VectorXd c = b;
  lb_.triangularView<Eigen::Lower>().solveInPlace(c);  // L_B⁻¹ b
  w_ = c;
  lb_.triangularView<Eigen::Lower>().transpose().solveInPlace(w_);
  luu_.triangularView<Eigen::Lower>().transpose().solveInPlace(w_);

  // Titsias's bound, with log|Q_ff + Λ| = log|Λ| + log|B| and
  // yᵀ(Q_ff + Λ)⁻¹y = yᵀΛ⁻¹y - |L_B⁻¹ b|² (Woodbury).
  const double quad = yn.dot(inv_noise.cwiseProduct(yn)) - c.squaredNorm();
  const double logdet = -inv_noise.array().log().sum() + 2.0 * lb_.diagonal().array().log().sum();
  const double trace = residual_.dot(inv_noise);
  bound_ = -0.5 * (quad + logdet + static_cast<double>(n) * kLog2Pi) - 0.5 * trace;
}

std::shared_ptr<SparseGp> SparseGp::appended(const RowMatrix &x, const std::vector<uint32_t> &levels,
                                             const Eigen::VectorXd &y) const {
  check_data(x, levels, y, dim_, num_levels_);
  auto out = std::make_shared<SparseGp>(*this);
  const Eigen::Index n0 = y_.size(), k = y.size();
  out->x_.conservativeResize(n0 + k, static_cast<Eigen::Index>(dim_));
  out->x_.bottomRows(k) = x;
  out->levels_.insert(out->levels_.end(), levels.begin(), levels.end());
  out->y_.conservativeResize(n0 + k);
  out->y_.tail(k) = y;
  if (n0 == 0 || inducing_.empty()) {
    out->build();
    return out;
  }
  const OutputScale scale = output_scale(out->y_);
  out->y_mean_ = scale.mean;
  out->y_std_ = scale.sd;
  out->append_rows(n0);
  out->solve();
  return out;
}

void SparseGp::append_rows(Eigen::Index first) {
  const Ar1Covariance &cov = *covariance_;
  const double tol = tolerance();
  const Eigen::Index n = y_.size();
  residual_.conservativeResize(n);
  Eigen::VectorXd gr, col, scaled_col;
  for (Eigen::Index r = first; r < n; ++r) {
    const Eigen::Index m = static_cast<Eigen::Index>(inducing_.size());
    const double *xr = x_.row(r).data();
    const uint32_t lr = levels_[static_cast<size_t>(r)];
    // The row over the inducing variables so far, L_uu⁻¹ k_u(x_r), and its
    // share of B.
    gr.resize(m);
    against_inducing(xr, lr, gr.data());
    luu_.triangularView<Eigen::Lower>().solveInPlace(gr);
    g_.add_row(gr);
    b_mat_.selfadjointView<Eigen::Lower>().rankUpdate(gr, 1.0 / hyperparameters().noise[lr]);
    const double left = cov(xr, lr, xr, lr) - gr.squaredNorm();
    residual_[r] = std::max(0.0, left);
    if (!(left > tol)) continue;
    // x_r becomes inducing point m: G's column m over the rows so far, as
    // the pivoted Cholesky computes it (earlier pivots exactly zero).
    const double pivot = std::sqrt(left);
    col.resize(r + 1);
    cov.against(xr, &lr, 1, x_.data(), levels_.data(), static_cast<size_t>(r + 1), col.data());
    col -= g_.times(gr);
    col /= pivot;
    col[r] = pivot;
    for (size_t p : inducing_) col[static_cast<Eigen::Index>(p)] = 0.0;
    residual_.head(r + 1) = (residual_.head(r + 1) - col.cwiseAbs2()).cwiseMax(0.0);
    residual_[r] = 0.0;
    for (size_t p : inducing_) residual_[static_cast<Eigen::Index>(p)] = 0.0;
    // B's new row and column: Gᵀ Λ⁻¹ g_m over the rows so far.
    scaled_col.resize(r + 1);
    for (Eigen::Index i = 0; i <= r; ++i) scaled_col[i] = col[i] / hyperparameters().noise[levels_[static_cast<size_t>(i)]];
    b_mat_.conservativeResize(m + 1, m + 1);
    b_mat_.row(m).head(m) = g_.transpose_times(scaled_col).transpose();
    b_mat_(m, m) = 1.0 + col.dot(scaled_col);
    g_.add_column(col);
    luu_.conservativeResize(m + 1, m + 1);
    luu_.col(m).setZero();
    luu_.row(m).head(m) = gr.transpose();
    luu_(m, m) = pivot;
    inducing_.push_back(static_cast<size_t>(r));
    z_.conservativeResize(m + 1, Eigen::NoChange);
    z_.row(m) = x_.row(r);
    z_levels_.push_back(lr);
  }
  b_mat_.triangularView<Eigen::StrictlyUpper>() = b_mat_.transpose();
}

double SparseGp::normalised_variational_bound() const { return bound_; }

void SparseGp::against_inducing(const double *x, uint32_t level, double *out) const {
  covariance_->against(x, &level, 1, z_.data(), z_levels_.data(), inducing_.size(), out);
}

void SparseGp::predict(const double *x, uint32_t level, double &mean, double &var, double *grad_mean,
                       double *grad_var) const {
  check_point(x, level, dim_, num_levels_);
  const Ar1Covariance &cov = *covariance_;
  const double s2 = y_std_ * y_std_;
  const double prior_var = cov(x, level, x, level);
  if (grad_mean) std::fill(grad_mean, grad_mean + dim_, 0.0);
  if (grad_var) std::fill(grad_var, grad_var + dim_, 0.0);
  const Eigen::Index m = static_cast<Eigen::Index>(inducing_.size());
  if (m == 0) {
    mean = y_mean_;
    var = prior_var * s2;
    return;
  }
  thread_local Eigen::VectorXd k, v, t;
  k.resize(m);
  against_inducing(x, level, k.data());
  mean = y_mean_ + y_std_ * k.dot(w_);
  v = k;
  luu_.triangularView<Eigen::Lower>().solveInPlace(v);
  t = v;
  lb_.triangularView<Eigen::Lower>().solveInPlace(t);
  var = std::max(0.0, prior_var - v.squaredNorm() + t.squaredNorm()) * s2;
  if (!grad_mean && !grad_var) return;
  // ∂var/∂k_u = -2 L_uu⁻ᵀ (v - B⁻¹ v); k(x, x) is stationary.
  lb_.triangularView<Eigen::Lower>().transpose().solveInPlace(t);  // B⁻¹ v
  t = v - t;
  luu_.triangularView<Eigen::Lower>().transpose().solveInPlace(t);
  thread_local std::vector<double> g;
  g.assign(dim_, 0.0);
  for (Eigen::Index j = 0; j < m; ++j) {
    std::fill(g.begin(), g.end(), 0.0);
    cov.add_grad_a(x, level, z_.row(j).data(), z_levels_[static_cast<size_t>(j)], 1.0, g.data());
    const double wm = y_std_ * w_[j], wv = -2.0 * s2 * t[j];
    for (size_t c = 0; c < dim_; ++c) {
      if (grad_mean) grad_mean[c] += wm * g[c];
      if (grad_var) grad_var[c] += wv * g[c];
    }
  }
}

double SparseGp::posterior_mean(const double *x, uint32_t level) const {
  check_point(x, level, dim_, num_levels_);
  const Eigen::Index m = static_cast<Eigen::Index>(inducing_.size());
  if (m == 0) return y_mean_;
  thread_local Eigen::VectorXd k;
  k.resize(m);
  against_inducing(x, level, k.data());
  return y_mean_ + y_std_ * k.dot(w_);
}

void SparseGp::joint(const double *xs, const uint32_t *levels, size_t p, double *mean, double *cov) const {
  for (size_t a = 0; a < p; ++a) check_point(xs + a * dim_, levels[a], dim_, num_levels_);
  const Eigen::Index pp = static_cast<Eigen::Index>(p);
  Eigen::Map<RowMatrix> out_cov(cov, pp, pp);
  out_cov = covariance_->block(xs, levels, p, xs, levels, p);
  Eigen::MatrixXd v = covariance_->block(z_.data(), z_levels_.data(), inducing_.size(), xs, levels, p);
  Eigen::Map<Eigen::VectorXd>(mean, pp) = (v.transpose() * w_).array() * y_std_ + y_mean_;
  luu_.triangularView<Eigen::Lower>().solveInPlace(v);
  Eigen::MatrixXd t = v;
  lb_.triangularView<Eigen::Lower>().solveInPlace(t);
  out_cov.noalias() -= v.transpose() * v;
  out_cov.noalias() += t.transpose() * t;
  out_cov *= y_std_ * y_std_;
}

void SparseGp::cross_covariance(const double *x, uint32_t level, const double *xs, const uint32_t *levels, size_t r,
                                double *cov, double *grad) const {
  check_point(x, level, dim_, num_levels_);
  for (size_t a = 0; a < r; ++a) check_point(xs + a * dim_, levels[a], dim_, num_levels_);
  const Ar1Covariance &prior = *covariance_;
  const Eigen::Index m = static_cast<Eigen::Index>(inducing_.size()), rr = static_cast<Eigen::Index>(r);
  const double s2 = y_std_ * y_std_;
  Eigen::VectorXd vx(m);
  against_inducing(x, level, vx.data());
  luu_.triangularView<Eigen::Lower>().solveInPlace(vx);
  Eigen::VectorXd tx = vx;
  lb_.triangularView<Eigen::Lower>().solveInPlace(tx);
  Eigen::MatrixXd vs = prior.block(z_.data(), z_levels_.data(), inducing_.size(), xs, levels, r);
  luu_.triangularView<Eigen::Lower>().solveInPlace(vs);
  Eigen::MatrixXd ts = vs;
  lb_.triangularView<Eigen::Lower>().solveInPlace(ts);
  Eigen::Map<Eigen::VectorXd> out(cov, rr);
  out = ts.transpose() * tx - vs.transpose() * vx;
  for (Eigen::Index a = 0; a < rr; ++a) out[a] = (out[a] + prior(x, level, xs + a * dim_, levels[a])) * s2;
  if (!grad) return;
  // ∂cov_a/∂x = ∂k(x, x_a)/∂x - Σ_j P_ja ∂k(x, u_j)/∂x, P = L_uu⁻ᵀ (V_s - B⁻¹ V_s).
  lb_.triangularView<Eigen::Lower>().transpose().solveInPlace(ts);
  Eigen::MatrixXd pm = vs - ts;
  luu_.triangularView<Eigen::Lower>().transpose().solveInPlace(pm);
  RowMatrix gk = RowMatrix::Zero(m, static_cast<Eigen::Index>(dim_));
  for (Eigen::Index j = 0; j < m; ++j)
    prior.add_grad_a(x, level, z_.row(j).data(), z_levels_[static_cast<size_t>(j)], 1.0, gk.row(j).data());
  Eigen::Map<RowMatrix> g(grad, rr, static_cast<Eigen::Index>(dim_));
  g.noalias() = -(pm.transpose() * gk);
  for (Eigen::Index a = 0; a < rr; ++a) prior.add_grad_a(x, level, xs + a * dim_, levels[a], 1.0, g.row(a).data());
  g *= s2;
}

void SparseGp::predict_batch(const double *xs, const uint32_t *levels, size_t p, double *mean, double *var) const {
  const Ar1Covariance &prior = *covariance_;
  const double s2 = y_std_ * y_std_;
  for (size_t start = 0; start < p; start += kChunk) {
    const size_t count = std::min(kChunk, p - start);
    const double *xc = xs + start * dim_;
    for (size_t a = 0; a < count; ++a) check_point(xc + a * dim_, levels[start + a], dim_, num_levels_);
    Eigen::MatrixXd v = prior.block(z_.data(), z_levels_.data(), inducing_.size(), xc, levels + start, count);
    Eigen::Map<Eigen::VectorXd>(mean + start, static_cast<Eigen::Index>(count)) =
        (v.transpose() * w_).array() * y_std_ + y_mean_;
    luu_.triangularView<Eigen::Lower>().solveInPlace(v);
    Eigen::MatrixXd t = v;
    lb_.triangularView<Eigen::Lower>().solveInPlace(t);
    for (size_t a = 0; a < count; ++a) {
      const double *x = xc + a * dim_;
      const auto col = static_cast<Eigen::Index>(a);
      var[start + a] = std::max(0.0, prior(x, levels[start + a], x, levels[start + a]) - v.col(col).squaredNorm() +
                                         t.col(col).squaredNorm()) * s2;
    }
  }
}

void SparseGp::cross_covariance_batch(const double *xs, const uint32_t *levels, size_t p, const double *rs,
                                      const uint32_t *rs_levels, size_t r, double *cov) const {
  if (p == 0 || r == 0) return;
  for (size_t a = 0; a < p; ++a) check_point(xs + a * dim_, levels[a], dim_, num_levels_);
  for (size_t a = 0; a < r; ++a) check_point(rs + a * dim_, rs_levels[a], dim_, num_levels_);
  const Ar1Covariance &prior = *covariance_;
  auto whitened = [&](const double *pts, const uint32_t *lv, size_t count, Eigen::MatrixXd &v, Eigen::MatrixXd &t) {
    v = prior.block(z_.data(), z_levels_.data(), inducing_.size(), pts, lv, count);
    luu_.triangularView<Eigen::Lower>().solveInPlace(v);
    t = v;
    lb_.triangularView<Eigen::Lower>().solveInPlace(t);
  };
  Eigen::MatrixXd vr, tr, vx, tx;
  whitened(rs, rs_levels, r, vr, tr);
  Eigen::Map<RowMatrix> out(cov, static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(r));
  for (size_t start = 0; start < p; start += kChunk) {
    const size_t count = std::min(kChunk, p - start);
    whitened(xs + start * dim_, levels + start, count, vx, tx);
    out.middleRows(static_cast<Eigen::Index>(start), static_cast<Eigen::Index>(count)) =
        (prior.block(xs + start * dim_, levels + start, count, rs, rs_levels, r) - vx.transpose() * vr +
         tx.transpose() * tr) * (y_std_ * y_std_);
  }
}

}  // namespace mfal::model
