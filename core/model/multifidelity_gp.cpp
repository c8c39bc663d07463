#include "model/multifidelity_gp.hpp"

#include "model/cholesky.hpp"
#include "model/model_data.hpp"

#include <mfal/cpp/errors.hpp>

#include <Eigen/Cholesky>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <string>

namespace mfal::model {

namespace {

// Per-thread scratch for predict, so the hot path does not allocate once
// warmed up (std::vector keeps its capacity; Eigen's resize would not).
struct PredictScratch {
  std::vector<double> k, v, g;
};
PredictScratch &scratch(size_t n, size_t d) {
  thread_local PredictScratch s;
  s.k.resize(n);
  s.v.resize(n);
  s.g.resize(d);
  return s;
}

using VecMap = Eigen::Map<Eigen::VectorXd>;

// Every change of a factor gets a number never used before, so a cache
// keyed by it cannot mistake another (or a changed) model for this one.
std::atomic<uint64_t> g_factor_versions{0};

// Per thread: L⁻¹ K(X, S) of the last point set S that cross_covariance
// was asked about. Entropy search asks with the same representers for every
// candidate of an iteration; the cached block is the one the call computed,
// so the values are bit for bit those of a fresh computation.
struct WhitenedSet {
  uint64_t version = 0;
  std::vector<double> xs;
  std::vector<uint32_t> levels;
  Eigen::MatrixXd v;
};

}  // namespace

MultiFidelityGp::MultiFidelityGp(size_t dim, uint32_t num_levels, KernelType kernel, LevelScaleForm form)
    : dim_(dim), num_levels_(num_levels), kernel_type_(kernel), x_(0, static_cast<Eigen::Index>(dim)) {
  if (dim == 0) throw sdk::InvalidArgument("model: dimension must be positive");
  if (num_levels == 0) throw sdk::InvalidArgument("model: at least one level is needed");
  covariance_ = std::make_shared<Ar1Covariance>(Ar1Hyperparameters(kernel, dim, num_levels, std::move(form)));
  version_ = ++g_factor_versions;
}

void MultiFidelityGp::check_point(const double *x, uint32_t level) const {
  model::check_point(x, level, dim_, num_levels_);
}

void MultiFidelityGp::observation(size_t i, double *x, uint32_t &level, double &y) const {
  read_observation(x_, levels_, y_, i, x, level, y);
}

double MultiFidelityGp::noise_variance(uint32_t level) const {
  return noise_in_output_units(hyperparameters(), level, y_std_);
}

void MultiFidelityGp::set_data(const RowMatrix &x, const std::vector<uint32_t> &levels, const Eigen::VectorXd &y) {
  check_data(x, levels, y, dim_, num_levels_);
  // Strong guarantee: a failed factorisation leaves the old state.
  RowMatrix old_x = std::move(x_);
  std::vector<uint32_t> old_levels = std::move(levels_);
  Eigen::VectorXd old_y = std::move(y_);
  const double old_mean = y_mean_, old_std = y_std_;
  x_ = x;
  levels_ = levels;
  y_ = y;
  try {
    renormalise();
  } catch (...) {
    x_ = std::move(old_x);
    levels_ = std::move(old_levels);
    y_ = std::move(old_y);
    y_mean_ = old_mean;
    y_std_ = old_std;
    throw;
  }
}

void MultiFidelityGp::renormalise() {
  const OutputScale scale = output_scale(y_);
  y_mean_ = scale.mean;
  y_std_ = scale.sd;
  factorise();
}

void MultiFidelityGp::set_hyperparameters(const Ar1Hyperparameters &params) {
  if (params.num_levels() != num_levels_ || params.dim() != dim_ || params.kernels.front().type() != kernel_type_ ||
      params.form.kind != level_scale().kind)
    throw sdk::InvalidArgument("model: hyperparameters do not match the model's dimension, levels, kernel or level scale");
  auto old = std::move(covariance_);
  version_ = ++g_factor_versions;
  covariance_ = std::make_shared<Ar1Covariance>(params);
  try {
    factorise();
  } catch (...) {
    covariance_ = std::move(old);  // the factor and alpha were not touched
    throw;
  }
}

Eigen::VectorXd MultiFidelityGp::normalised_targets() const { return (y_.array() - y_mean_) / y_std_; }

std::shared_ptr<MultiFidelityGp> MultiFidelityGp::appended(const RowMatrix &x, const std::vector<uint32_t> &levels,
                                                           const Eigen::VectorXd &y) const {
  check_data(x, levels, y, dim_, num_levels_);
  auto out = std::make_shared<MultiFidelityGp>(*this);
  const Eigen::Index n0 = y_.size(), k = y.size();
  out->x_.conservativeResize(n0 + k, static_cast<Eigen::Index>(dim_));
  out->x_.bottomRows(k) = x;
  out->levels_.insert(out->levels_.end(), levels.begin(), levels.end());
  out->y_.conservativeResize(n0 + k);
  out->y_.tail(k) = y;
  const OutputScale scale = output_scale(out->y_);
  out->y_mean_ = scale.mean;
  out->y_std_ = scale.sd;
  if (n0 == 0 || jitter_ > 0.0) {
    out->factorise();
    return out;
  }
  // K21ᵀ (n0 × k) and K22, entry by entry as factorise builds K.
  const Ar1Covariance &cov = *covariance_;
  Eigen::MatrixXd l21t(n0, k), s(k, k);
  for (Eigen::Index a = 0; a < k; ++a) {
    const double *xa = x.row(a).data();
    const uint32_t la = levels[static_cast<size_t>(a)];
    for (Eigen::Index i = 0; i < n0; ++i)
      l21t(i, a) = cov(xa, la, x_.row(i).data(), levels_[static_cast<size_t>(i)]);
    for (Eigen::Index b = 0; b <= a; ++b) s(a, b) = s(b, a) = cov(xa, la, x.row(b).data(), levels[static_cast<size_t>(b)]);
    s(a, a) += hyperparameters().noise[la];
  }
  chol_.triangularView<Eigen::Lower>().solveInPlace(l21t);  // L11⁻¹ K12
  s.noalias() -= l21t.transpose() * l21t;
  Eigen::LLT<Eigen::MatrixXd> schur(s);
  if (schur.info() != Eigen::Success) {
    out->factorise();
    return out;
  }
  out->chol_.setZero(n0 + k, n0 + k);
  out->chol_.topLeftCorner(n0, n0) = chol_;
  out->chol_.bottomLeftCorner(k, n0) = l21t.transpose();
  out->chol_.bottomRightCorner(k, k) = schur.matrixL();
  out->version_ = ++g_factor_versions;
  out->update_alpha();
  return out;
}

void MultiFidelityGp::factorise() {
  version_ = ++g_factor_versions;
  const Eigen::Index n = y_.size();
  Eigen::MatrixXd k(n, n);
  const Ar1Covariance &cov = *covariance_;
  for (Eigen::Index i = 0; i < n; ++i) {
    const uint32_t li = levels_[static_cast<size_t>(i)];
    for (Eigen::Index j = 0; j <= i; ++j) k(i, j) = k(j, i) = cov(x_.row(i).data(), li, x_.row(j).data(),
                                                                  levels_[static_cast<size_t>(j)]);
    k(i, i) += hyperparameters().noise[li];
  }
  jitter_ = robust_cholesky(k, chol_);
  update_alpha();
}

void MultiFidelityGp::update_alpha() {
  alpha_ = normalised_targets();
  chol_.triangularView<Eigen::Lower>().solveInPlace(alpha_);
  chol_.triangularView<Eigen::Lower>().transpose().solveInPlace(alpha_);
}

void MultiFidelityGp::cross_prior(const double *x, const uint32_t *levels, size_t count, double *out) const {
  covariance_->against(x, levels, count, x_.data(), levels_.data(), num_observations(), out);
}

void MultiFidelityGp::cross_prior_columns(const double *xs, const uint32_t *levels, size_t m, double *out) const {
  const size_t n = num_observations();
  for (size_t a = 0; a < m;) {
    const double *x = xs + a * dim_;
    size_t b = a + 1;  // [a, b): the same point
    while (b < m && std::memcmp(xs + b * dim_, x, dim_ * sizeof(double)) == 0) ++b;
    cross_prior(x, levels + a, b - a, out + a * n);
    a = b;
  }
}

double MultiFidelityGp::normalised_log_marginal_likelihood() const {
  return gaussian_log_density(normalised_targets().dot(alpha_), chol_);
}

double MultiFidelityGp::log_marginal_likelihood() const {
  return normalised_log_marginal_likelihood() - static_cast<double>(y_.size()) * std::log(y_std_);
}

void MultiFidelityGp::predict(const double *x, uint32_t level, double &mean, double &var, double *grad_mean,
                              double *grad_var) const {
  check_point(x, level);
  const size_t n = num_observations();
  const double s2 = y_std_ * y_std_;
  const double prior_var = (*covariance_)(x, level, x, level);
  if (grad_mean) std::fill(grad_mean, grad_mean + dim_, 0.0);
  if (grad_var) std::fill(grad_var, grad_var + dim_, 0.0);
  if (n == 0) {
    mean = y_mean_;
    var = prior_var * s2;
    return;
  }
  PredictScratch &ws = scratch(n, dim_);
  VecMap k(ws.k.data(), static_cast<Eigen::Index>(n));
  VecMap v(ws.v.data(), static_cast<Eigen::Index>(n));
  cross_prior(x, &level, 1, k.data());
  mean = y_mean_ + y_std_ * k.dot(alpha_);
  v = k;
  chol_.triangularView<Eigen::Lower>().solveInPlace(v);
  var = std::max(0.0, prior_var - v.squaredNorm()) * s2;
  if (!grad_mean && !grad_var) return;
  // ∂mean/∂x = Σ_j alpha_j ∂k_j/∂x; ∂var/∂x = ∂k**/∂x - 2 Σ_j (K⁻¹k)_j ∂k_j/∂x
  // (k** is stationary in the constant form, so its own gradient vanishes).
  chol_.triangularView<Eigen::Lower>().transpose().solveInPlace(v);  // v = K⁻¹ k
  const Ar1Covariance &cov = *covariance_;
  double *g = ws.g.data();
  for (size_t j = 0; j < n; ++j) {
    std::fill(g, g + dim_, 0.0);
    cov.add_grad_a(x, level, x_.row(static_cast<Eigen::Index>(j)).data(), levels_[j], 1.0, g);
    const double wm = y_std_ * alpha_[static_cast<Eigen::Index>(j)], wv = -2.0 * s2 * v[static_cast<Eigen::Index>(j)];
    for (size_t c = 0; c < dim_; ++c) {
      if (grad_mean) grad_mean[c] += wm * g[c];
      if (grad_var) grad_var[c] += wv * g[c];
    }
  }
  if (grad_var) cov.add_grad_variance(x, level, s2, grad_var);
}

double MultiFidelityGp::posterior_mean(const double *x, uint32_t level) const {
  check_point(x, level);
  const size_t n = num_observations();
  if (n == 0) return y_mean_;
  PredictScratch &ws = scratch(n, dim_);
  VecMap k(ws.k.data(), static_cast<Eigen::Index>(n));
  cross_prior(x, &level, 1, k.data());
  return y_mean_ + y_std_ * k.dot(alpha_);
}

void MultiFidelityGp::joint(const double *xs, const uint32_t *levels, size_t m, double *mean, double *cov) const {
  const Eigen::Index n = y_.size(), mm = static_cast<Eigen::Index>(m);
  for (size_t a = 0; a < m; ++a) check_point(xs + a * dim_, levels[a]);
  const Ar1Covariance &prior = *covariance_;
  Eigen::Map<RowMatrix> out_cov(cov, mm, mm);
  for (Eigen::Index a = 0; a < mm; ++a)
    for (Eigen::Index b = 0; b <= a; ++b)
      out_cov(a, b) = out_cov(b, a) = prior(xs + a * dim_, levels[a], xs + b * dim_, levels[b]);
  Eigen::MatrixXd ks(n, mm);  // column a: k(x_a) against the data
  cross_prior_columns(xs, levels, m, ks.data());
  Eigen::Map<Eigen::VectorXd> out_mean(mean, mm);
  out_mean = (ks.transpose() * alpha_).array() * y_std_ + y_mean_;
  chol_.triangularView<Eigen::Lower>().solveInPlace(ks);  // V = L⁻¹ K*
  out_cov.noalias() -= ks.transpose() * ks;
  out_cov *= y_std_ * y_std_;
}

void MultiFidelityGp::cross_covariance(const double *x, uint32_t level, const double *xs, const uint32_t *levels,
                                       size_t m, double *cov, double *grad) const {
  check_point(x, level);
  for (size_t a = 0; a < m; ++a) check_point(xs + a * dim_, levels[a]);
  const Eigen::Index n = y_.size(), mm = static_cast<Eigen::Index>(m);
  const double s2 = y_std_ * y_std_;
  const Ar1Covariance &prior = *covariance_;
  Eigen::VectorXd kx(n);
  cross_prior(x, &level, 1, kx.data());
  // cov_a = k(x, x_a) - k_xᵀ K⁻¹ k_a
  const Eigen::MatrixXd &ks = whitened_cross_prior(xs, levels, m);
  chol_.triangularView<Eigen::Lower>().solveInPlace(kx);
  Eigen::Map<Eigen::VectorXd> out(cov, mm);
  out = -(ks.transpose() * kx);
  for (Eigen::Index a = 0; a < mm; ++a) out[a] = (out[a] + prior(x, level, xs + a * dim_, levels[a])) * s2;
  if (!grad) return;
  // ∂cov_a/∂x = ∂k(x, x_a)/∂x - Σ_i (K⁻¹ k_a)_i ∂k(x, X_i)/∂x
  Eigen::MatrixXd kinv_ks = ks;
  chol_.triangularView<Eigen::Lower>().transpose().solveInPlace(kinv_ks);  // B = K⁻¹ K*
  RowMatrix gk = RowMatrix::Zero(n, static_cast<Eigen::Index>(dim_));  // row i: ∂k(x, X_i)/∂x
  for (Eigen::Index i = 0; i < n; ++i) prior.add_grad_a(x, level, x_.row(i).data(), levels_[static_cast<size_t>(i)], 1.0, gk.row(i).data());
  Eigen::Map<RowMatrix> g(grad, mm, static_cast<Eigen::Index>(dim_));
  g.noalias() = -(kinv_ks.transpose() * gk);
  for (Eigen::Index a = 0; a < mm; ++a) prior.add_grad_a(x, level, xs + a * dim_, levels[a], 1.0, g.row(a).data());
  g *= s2;
}

const Eigen::MatrixXd &MultiFidelityGp::whitened_cross_prior(const double *xs, const uint32_t *levels,
                                                             size_t m) const {
  thread_local WhitenedSet cache;
  const size_t len = m * dim_;
  if (cache.version == version_ && cache.levels.size() == m && std::equal(levels, levels + m, cache.levels.begin()) &&
      std::equal(xs, xs + len, cache.xs.begin()))
    return cache.v;
  Eigen::MatrixXd ks(y_.size(), static_cast<Eigen::Index>(m));
  cross_prior_columns(xs, levels, m, ks.data());
  chol_.triangularView<Eigen::Lower>().solveInPlace(ks);
  cache.version = version_;
  cache.xs.assign(xs, xs + len);
  cache.levels.assign(levels, levels + m);
  cache.v = std::move(ks);
  return cache.v;
}

namespace {
constexpr size_t kBatchChunk = 64;  // points per block in the batched predictions
}  // namespace

Eigen::MatrixXd MultiFidelityGp::cross_prior_matrix(const double *xs, const uint32_t *levels, size_t m) const {
  for (size_t a = 0; a < m; ++a) check_point(xs + a * dim_, levels[a]);
  return covariance_->block(x_.data(), levels_.data(), levels_.size(), xs, levels, m);
}

// As predict per point, with K* (n × m) built as whole arrays and solved
// against L in one blocked triangular solve: mean = K*ᵀ alpha,
// var = k** - |L⁻¹ k*|² column by column.
void MultiFidelityGp::predict_batch(const double *xs, const uint32_t *levels, size_t m, double *mean,
                                    double *var) const {
  const double s2 = y_std_ * y_std_;
  const Ar1Covariance &prior = *covariance_;
  // Chunks of points keep the n × chunk blocks in cache.
  for (size_t start = 0; start < m; start += kBatchChunk) {
    const size_t count = std::min(kBatchChunk, m - start);
    const double *xc = xs + start * dim_;
    Eigen::MatrixXd ks = cross_prior_matrix(xc, levels + start, count);  // no data: 0 rows
    Eigen::Map<Eigen::VectorXd>(mean + start, ks.cols()) = (ks.transpose() * alpha_).array() * y_std_ + y_mean_;
    chol_.triangularView<Eigen::Lower>().solveInPlace(ks);
    for (Eigen::Index a = 0; a < ks.cols(); ++a) {
      const double *x = xc + a * dim_;
      var[start + a] = std::max(0.0, prior(x, levels[start + a], x, levels[start + a]) - ks.col(a).squaredNorm()) * s2;
    }
  }
}

// cov(x_a, r_b) = k(x_a, r_b) - (L⁻¹ k_a)ᵀ (L⁻¹ k_b): one solve per side for
// the whole batch instead of one per point.
void MultiFidelityGp::cross_covariance_batch(const double *xs, const uint32_t *levels, size_t m, const double *rs,
                                             const uint32_t *rs_levels, size_t r, double *cov) const {
  if (m == 0 || r == 0) return;
  Eigen::MatrixXd vr = cross_prior_matrix(rs, rs_levels, r);
  chol_.triangularView<Eigen::Lower>().solveInPlace(vr);
  Eigen::Map<RowMatrix> out(cov, static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(r));
  for (size_t start = 0; start < m; start += kBatchChunk) {
    const size_t count = std::min(kBatchChunk, m - start);
    Eigen::MatrixXd vx = cross_prior_matrix(xs + start * dim_, levels + start, count);
    chol_.triangularView<Eigen::Lower>().solveInPlace(vx);
    out.middleRows(static_cast<Eigen::Index>(start), vx.cols()) =
        (covariance_->block(xs + start * dim_, levels + start, count, rs, rs_levels, r) - vx.transpose() * vr) *
        (y_std_ * y_std_);
  }
}

}  // namespace mfal::model
