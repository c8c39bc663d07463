#include "model/kernel.hpp"

#include <mfal/cpp/errors.hpp>

#include <cmath>

namespace mfal::model {

namespace {
const double kSqrt5 = std::sqrt(5.0);
}

Kernel::Kernel(KernelType type, size_t dim)
    : type_(type), lengthscales_(Eigen::VectorXd::Ones(static_cast<Eigen::Index>(dim))),
      inv_ls2_(Eigen::VectorXd::Ones(static_cast<Eigen::Index>(dim))) {
  if (dim == 0) throw sdk::InvalidArgument("kernel: dimension must be positive");
}

void Kernel::set_variance(double variance) {
  if (!(variance > 0.0) || !std::isfinite(variance)) throw sdk::InvalidArgument("kernel: variance must be positive");
  variance_ = variance;
}

void Kernel::set_lengthscales(const Eigen::VectorXd &lengthscales) {
  if (lengthscales.size() != lengthscales_.size()) throw sdk::InvalidArgument("kernel: wrong number of lengthscales");
  for (Eigen::Index k = 0; k < lengthscales.size(); ++k)
    if (!(lengthscales[k] > 0.0) || !std::isfinite(lengthscales[k]))
      throw sdk::InvalidArgument("kernel: lengthscales must be positive");
  lengthscales_ = lengthscales;
  inv_ls2_ = lengthscales_.array().square().inverse();
}

void Kernel::log_params(double *out) const {
  out[0] = std::log(variance_);
  for (Eigen::Index k = 0; k < lengthscales_.size(); ++k) out[k + 1] = std::log(lengthscales_[k]);
}

void Kernel::set_log_params(const double *params) {
  set_variance(std::exp(params[0]));
  Eigen::VectorXd ls(lengthscales_.size());
  for (Eigen::Index k = 0; k < ls.size(); ++k) ls[k] = std::exp(params[k + 1]);
  set_lengthscales(ls);
}

// RBF: p = exp(-r²/2). Matérn 5/2: p = (1 + √5 r + 5r²/3) exp(-√5 r)
// (R&W eq. 4.17), whose derivative in r² is -(5/6)(1 + √5 r) exp(-√5 r),
// finite at r = 0.
double Kernel::profile(double r2) const {
  if (type_ == KernelType::Rbf) return std::exp(-0.5 * r2);
  const double r = std::sqrt(r2);
  return (1.0 + kSqrt5 * r + (5.0 / 3.0) * r2) * std::exp(-kSqrt5 * r);
}

Eigen::ArrayXXd Kernel::profile(const Eigen::ArrayXXd &r2) const {
  if (type_ == KernelType::Rbf) return (-0.5 * r2).exp();
  const Eigen::ArrayXXd r = r2.sqrt();
  return (1.0 + kSqrt5 * r + (5.0 / 3.0) * r2) * (-kSqrt5 * r).exp();
}

double Kernel::dprofile(double r2) const {
  if (type_ == KernelType::Rbf) return -0.5 * std::exp(-0.5 * r2);
  const double r = std::sqrt(r2);
  return -(5.0 / 6.0) * (1.0 + kSqrt5 * r) * std::exp(-kSqrt5 * r);
}

double Kernel::r2(const double *a, const double *b) const {
  double s = 0.0;
  for (Eigen::Index k = 0; k < inv_ls2_.size(); ++k) {
    const double diff = a[k] - b[k];
    s += diff * diff * inv_ls2_[k];
  }
  return s;
}

double Kernel::value(const double *a, const double *b) const { return variance_ * profile(r2(a, b)); }

void Kernel::grad_a(const double *a, const double *b, double *out) const {
  for (Eigen::Index k = 0; k < inv_ls2_.size(); ++k) out[k] = 0.0;
  add_grad_a(a, b, 1.0, out);
}

// ∂k/∂a_k = 2 σ² p'(r²) (a_k - b_k) / ℓ_k².
void Kernel::add_grad_a(const double *a, const double *b, double scale, double *out) const {
  const double c = scale * 2.0 * variance_ * dprofile(r2(a, b));
  for (Eigen::Index k = 0; k < inv_ls2_.size(); ++k) out[k] += c * (a[k] - b[k]) * inv_ls2_[k];
}

// ∂k/∂log σ² = k; ∂k/∂log ℓ_k = σ² p'(r²) ∂r²/∂log ℓ_k = -2 σ² p' Δ_k²/ℓ_k².
void Kernel::grad_log_params(const double *a, const double *b, double *out) const {
  const double s2 = r2(a, b);
  out[0] = variance_ * profile(s2);
  const double c = -2.0 * variance_ * dprofile(s2);
  for (Eigen::Index k = 0; k < inv_ls2_.size(); ++k) {
    const double diff = a[k] - b[k];
    out[k + 1] = c * diff * diff * inv_ls2_[k];
  }
}

}  // namespace mfal::model
