// Gaussian-process regression under the AR1 multi-fidelity prior
// (ar1_prior.hpp); one level is plain GP regression. Outputs are normalised
// by the mean and standard deviation of the data (zero prior mean in
// normalised units); every Surrogate method answers in observation units.
//
// Posterior (R&W 2006, Algorithm 2.1): K = Σ_prior + diag(noise) = L Lᵀ,
// alpha = K⁻¹ y; mean = k*ᵀ alpha, var = k** - |L⁻¹ k*|².
// Data of the levels need not be nested: the joint covariance spans them all.
#pragma once

#include "model/ar1_prior.hpp"
#include "model/surrogate.hpp"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace mfal::model {

class MultiFidelityGp final : public Surrogate {
 public:
  MultiFidelityGp(size_t dim, uint32_t num_levels, KernelType kernel = KernelType::Rbf, LevelScaleForm form = {});

  // Surrogate (observation units).
  size_t dim() const override { return dim_; }
  uint32_t num_levels() const override { return num_levels_; }
  size_t num_observations() const override { return static_cast<size_t>(y_.size()); }
  void observation(size_t i, double *x, uint32_t &level, double &y) const override;
  double noise_variance(uint32_t level) const override;
  void predict(const double *x, uint32_t level, double &mean, double &var, double *grad_mean,
               double *grad_var) const override;
  double posterior_mean(const double *x, uint32_t level) const override;
  void joint(const double *xs, const uint32_t *levels, size_t n, double *mean, double *cov) const override;
  void cross_covariance(const double *x, uint32_t level, const double *xs, const uint32_t *levels, size_t n,
                        double *cov, double *grad) const override;
  void predict_batch(const double *xs, const uint32_t *levels, size_t n, double *mean, double *var) const override;
  void cross_covariance_batch(const double *xs, const uint32_t *levels, size_t n, const double *rs,
                              const uint32_t *rs_levels, size_t r, double *cov) const override;

  KernelType kernel_type() const { return kernel_type_; }
  const LevelScaleForm &level_scale() const { return hyperparameters().form; }

  // Replaces the data (X: n × dim), recomputes the normalisation and the
  // factorisation. Throws sdk::InvalidArgument on non-finite values, a
  // level out of range or mismatched sizes.
  void set_data(const RowMatrix &x, const std::vector<uint32_t> &levels, const Eigen::VectorXd &y);
  // This model with k more observations at the same hyperparameters (q > 1
  // fantasies): the factor grows by the new rows, L21 = K21 L11⁻ᵀ and
  // L22 = chol(K22 - L21 L21ᵀ), O(n² k + k³) instead of the O((n + k)³)
  // refactorisation. Where the factor needed jitter, or the Schur complement
  // does not factorise, it refactorises all the data (as set_data would).
  std::shared_ptr<MultiFidelityGp> appended(const RowMatrix &x, const std::vector<uint32_t> &levels,
                                            const Eigen::VectorXd &y) const;

  // Hyperparameters in normalised units; setting them refactorises.
  const Ar1Hyperparameters &hyperparameters() const { return covariance_->params(); }
  void set_hyperparameters(const Ar1Hyperparameters &params);
  // Recomputes mean/std from the current data and refactorises (a refit
  // calls it first).
  void renormalise();

  double y_mean() const { return y_mean_; }
  double y_std() const { return y_std_; }
  const RowMatrix &inputs() const { return x_; }
  const std::vector<uint32_t> &levels() const { return levels_; }
  const Eigen::VectorXd &targets() const { return y_; }  // observation units
  Eigen::VectorXd normalised_targets() const;
  double jitter() const { return jitter_; }

  // log p(y | θ) of the normalised data at the current hyperparameters;
  // log_marginal_likelihood() adds the Jacobian -n log(std) of the
  // normalisation, giving the density of the data in observation units.
  double normalised_log_marginal_likelihood() const;
  double log_marginal_likelihood() const;

  // Latent prior covariance in normalised units (for tests and fitting).
  const Ar1Covariance &prior() const { return *covariance_; }

 private:
  void check_point(const double *x, uint32_t level) const;
  void factorise();
  void update_alpha();
  // k(x, levels[t]) against every observation into out + t·n (count
  // columns of n), normalised units; each kernel value is computed once
  // for all the levels.
  void cross_prior(const double *x, const uint32_t *levels, size_t count, double *out) const;
  // Column a of out (n × m): k(x_a, levels[a]) against every observation,
  // consecutive columns at the same point (bit for bit) sharing their kernel
  // values, as joint's f_l(x) and f_top(x) do.
  void cross_prior_columns(const double *xs, const uint32_t *levels, size_t m, double *out) const;
  // Column a: k(x_a, level_a) against every observation (n × m), points checked.
  Eigen::MatrixXd cross_prior_matrix(const double *xs, const uint32_t *levels, size_t m) const;
  // L⁻¹ [k(x_a) against every observation] (n × m) as cross_covariance
  // computes it, kept per thread for the last point set (valid until the
  // next call on this thread).
  const Eigen::MatrixXd &whitened_cross_prior(const double *xs, const uint32_t *levels, size_t m) const;

  size_t dim_;
  uint32_t num_levels_;
  KernelType kernel_type_;
  std::shared_ptr<const Ar1Covariance> covariance_;

  RowMatrix x_;
  std::vector<uint32_t> levels_;
  Eigen::VectorXd y_;  // observation units
  double y_mean_ = 0.0;
  double y_std_ = 1.0;

  Eigen::MatrixXd chol_;  // lower Cholesky factor of K (+ jitter)
  Eigen::VectorXd alpha_;  // K⁻¹ y_normalised
  double jitter_ = 0.0;
  uint64_t version_ = 0;  // of the factor and hyperparameters, unique across models
};

}  // namespace mfal::model
