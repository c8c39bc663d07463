// The AR1 (Kennedy & O'Hagan 2000) prior over q fidelity levels:
//   f_0 = g_0,   f_i = eta_i f_{i-1} + g_i   (i = 1 .. q-1),
// with independent zero-mean GPs g_i, each with its own kernel, and Gaussian
// observation noise per level. Unrolling the recursion,
//   cov(f_i(a), f_j(b)) = Σ_{l=0}^{min(i,j)} rho(l,i) rho(l,j) k_l(a, b),
//   rho(l,i) = Π_{m=l+1}^{i} eta_m   (empty product = 1).
// q = 1 is a plain GP. Values are in normalised output units. In the
// linear form (level_scale.hpp) each eta_m is rho_m(x), evaluated at the
// point it multiplies: rho(l,i) at a is Π rho_m(a).
#pragma once

#include "model/kernel.hpp"
#include "model/level_scale.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace mfal::model {

// Points as rows (n × dim), so that one point is a contiguous double[dim].
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Ar1Hyperparameters {
  // form.centre and form.width, when empty, become 0 and 1 per dimension.
  Ar1Hyperparameters(KernelType type, size_t dim, uint32_t num_levels, LevelScaleForm form = {});

  uint32_t num_levels() const { return static_cast<uint32_t>(kernels.size()); }
  size_t dim() const { return kernels.front().dim(); }

  std::vector<Kernel> kernels;  // k_l of g_l
  std::vector<double> noise;    // noise variance of observations at level l
  std::vector<double> eta;      // eta[l] scales f_{l-1}; eta[0] is unused (1)
  LevelScaleForm form;
  std::vector<double> slope;    // linear form: slope[l·dim + k] of rho_l in u_k (level 0's unused)

  bool varying() const { return form.kind == LevelScale::linear; }
  // u_k(x) and rho_l(x) = eta_l + Σ_k slope_lk u_k(x) (eta_l in the constant form).
  double u(const double *x, size_t k) const { return (x[k] - form.centre[k]) / form.width[k]; }
  double scale(uint32_t level, const double *x) const;

  // Packed log-space vector used for fitting: per level l the block
  // [log variance, log ℓ_1..ℓ_d, log noise] at l·(d+2), then eta_1..eta_{q-1}
  // (eta is unconstrained in sign, so it is not logged), then in the linear
  // form the slopes of levels 1..q-1, d each.
  static size_t packed_size(size_t dim, uint32_t num_levels, LevelScale kind = LevelScale::constant);
  size_t packed_size() const { return packed_size(dim(), num_levels(), form.kind); }
  void pack(double *out) const;
  void unpack(const double *params);
  size_t noise_index(uint32_t level) const { return level * (dim() + 2) + dim() + 1; }
  size_t eta_index(uint32_t level) const { return eta_index(dim(), num_levels(), level); }
  size_t slope_index(uint32_t level, size_t k) const { return slope_index(dim(), num_levels(), level, k); }
  static size_t eta_index(size_t dim, uint32_t num_levels, uint32_t level) {
    return num_levels * (dim + 2) + level - 1;
  }
  static size_t slope_index(size_t dim, uint32_t num_levels, uint32_t level, size_t k) {
    return num_levels * (dim + 3) - 1 + (level - 1) * dim + k;
  }
};

// The prior covariance of the AR1 model at fixed hyperparameters.
class Ar1Covariance {
 public:
  explicit Ar1Covariance(const Ar1Hyperparameters &params);

  const Ar1Hyperparameters &params() const { return params_; }
  // rho(l, i) of the constant form; rho_at of either form at the point x.
  double rho(uint32_t l, uint32_t i) const { return rho_(l, i); }
  double rho_at(uint32_t l, uint32_t i, const double *x) const;
  // Adds scale · ∂rho(l, i)(x)/∂x to out (dim values; nothing in the constant form).
  void add_rho_grad(uint32_t l, uint32_t i, const double *x, double scale, double *out) const;

  // cov(f_la(a), f_lb(b)), latent (noise-free).
  double operator()(const double *a, uint32_t la, const double *b, uint32_t lb) const;
  // out[t · nb + j] = cov(f_la[t](a), f_lb[j](b_j)) for count levels of one
  // point a against nb points b (row-major): operator()'s sums, term by term
  // in its order, each k_l(a, b_j) computed once for all the levels (so
  // operator()'s values bit for bit).
  void against(const double *a, const uint32_t *la, size_t count, const double *b, const uint32_t *lb, size_t nb,
               double *out) const;
  // The block out(i, j) = cov(f_la[i](a_i), f_lb[j](b_j)) for na points a
  // (row-major, na × dim) against nb points b, level by level as whole
  // arrays: the same sums as operator() with a vectorised exp.
  Eigen::MatrixXd block(const double *a, const uint32_t *la, size_t na, const double *b, const uint32_t *lb,
                        size_t nb) const;
  // Adds scale · ∂cov(f_la(a), f_lb(b))/∂a to out (dim values).
  void add_grad_a(const double *a, uint32_t la, const double *b, uint32_t lb, double scale, double *out) const;
  // Adds scale · d cov(f_l(x), f_l(x))/dx to out: the prior variance's
  // gradient, zero in the constant form (stationary kernels).
  void add_grad_variance(const double *x, uint32_t level, double scale, double *out) const;

 private:
  Ar1Hyperparameters params_;
  Eigen::MatrixXd rho_;  // rho_(l, i) for l <= i, 0 otherwise
};

}  // namespace mfal::model
