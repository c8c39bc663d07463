// Stationary ARD kernels k(a, b) = variance * profile(r²) with the scaled
// squared distance r² = Σ_k ((a_k - b_k) / ℓ_k)² (Rasmussen & Williams 2006,
// eqs. 4.9 and 4.17). Hyperparameters live in log space for fitting:
// [log variance, log ℓ_1, ..., log ℓ_d].
#pragma once

#include "model/kernel_type.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <string>

namespace mfal::model {

class Kernel {
 public:
  Kernel(KernelType type, size_t dim);

  KernelType type() const { return type_; }
  size_t dim() const { return static_cast<size_t>(lengthscales_.size()); }
  double variance() const { return variance_; }
  const Eigen::VectorXd &lengthscales() const { return lengthscales_; }
  void set_variance(double variance);
  void set_lengthscales(const Eigen::VectorXd &lengthscales);

  size_t num_params() const { return 1 + dim(); }
  // Writes / reads num_params() values.
  void log_params(double *out) const;
  void set_log_params(const double *params);

  // Profile p(r²) = k / variance and its derivative dp/d(r²).
  double profile(double r2) const;
  double dprofile(double r2) const;
  // The profile of a whole block of r² values at once (vectorised exp, so
  // within an ulp or two of the scalar one).
  Eigen::ArrayXXd profile(const Eigen::ArrayXXd &r2) const;

  double r2(const double *a, const double *b) const;
  double value(const double *a, const double *b) const;
  // ∂k(a, b)/∂a: dim() values.
  void grad_a(const double *a, const double *b, double *out) const;
  // out += scale · ∂k(a, b)/∂a (no allocation; the hot loops use it).
  void add_grad_a(const double *a, const double *b, double scale, double *out) const;
  // ∂k(a, b)/∂(log-hyperparameters): num_params() values.
  void grad_log_params(const double *a, const double *b, double *out) const;

  // 1 / ℓ_k², cached for the hot loops.
  const Eigen::VectorXd &inv_lengthscales2() const { return inv_ls2_; }

 private:
  KernelType type_;
  double variance_ = 1.0;
  Eigen::VectorXd lengthscales_;
  Eigen::VectorXd inv_ls2_;
};

}  // namespace mfal::model
