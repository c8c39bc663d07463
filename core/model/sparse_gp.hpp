// A sparse GP under the AR1 multi-fidelity prior (ar1_prior.hpp): the
// variational inducing-point approximation of Titsias (2009), whose
// predictive distribution is the DTC one (Quiñonero-Candela & Rasmussen
// 2005, sec. 5), on the same joint covariance over (x, level) as the exact
// model (multifidelity_gp.hpp). An inducing variable is the latent f_l(z) of
// one level at one point, so the approximation keeps the AR1 structure: a
// top-level prediction draws on lower-level inducing variables through
// rho(l, top) as the exact model draws on lower-level data.
//
// The inducing variables are a subset of the observations (inputs and
// levels), chosen by a pivoted Cholesky factorisation of the prior
// covariance of the data (pivoted_cholesky.hpp): the observation the chosen
// ones explain worst comes next, after the lowest observations of the top
// level (where a falsifier looks). The factorisation gives V = L_uu⁻¹ K_uf
// directly, so building the model costs O(n m²) and memory O(n m); a
// prediction costs O(m²), as an exact GP of m points does. With Λ the
// per-level noise, B = I + V Λ⁻¹ Vᵀ = L_B L_Bᵀ and b = V Λ⁻¹ y:
//   mean(x) = k_uᵀ L_uu⁻ᵀ B⁻¹ b,
//   var(x)  = k(x, x) - |L_uu⁻¹ k_u|² + |L_B⁻¹ L_uu⁻¹ k_u|².
// When every observation is an inducing point (m = n) this is the exact GP.
// Outputs are normalised as in the exact model.
#pragma once

#include "model/ar1_prior.hpp"
#include "model/grown_factor.hpp"
#include "model/surrogate.hpp"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace mfal::model {

struct SparseOptions {
  size_t max_inducing = 256;
  // Stop choosing inducing points once every observation's prior variance
  // left unexplained is below this fraction of the largest prior variance
  // and below a hundredth of the smallest noise variance.
  double relative_tolerance = 1e-10;
  // The lowest top-level observations made inducing points first.
  size_t lowest_first = 16;
};

class SparseGp final : public Surrogate {
 public:
  SparseGp(size_t dim, uint32_t num_levels, KernelType kernel, SparseOptions options = {});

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

  // Hyperparameters in normalised units (fitted elsewhere: see
  // fit_subset.hpp); setting them rebuilds.
  const Ar1Hyperparameters &hyperparameters() const { return covariance_->params(); }
  void set_hyperparameters(const Ar1Hyperparameters &params);
  // Replaces the data and rebuilds. Throws sdk::InvalidArgument as the exact
  // model does, before anything changes (B = I + V Λ⁻¹ Vᵀ is positive
  // definite by construction, so the build itself does not fail).
  void set_data(const RowMatrix &x, const std::vector<uint32_t> &levels, const Eigen::VectorXd &y);
  // This model with k more observations at the same hyperparameters (q > 1
  // fantasies), without rebuilding: each new row whose prior variance the
  // inducing variables leave unexplained (above the build's tolerance)
  // becomes an inducing point too, so that a fantasy where no inducing
  // point was still lowers the variance there; the factor grows by the new
  // rows and columns, O(n m k + m³) instead of the O(n m²) build. The
  // inducing points are the source's, then the new rows taken, in order.
  std::shared_ptr<SparseGp> appended(const RowMatrix &x, const std::vector<uint32_t> &levels,
                                     const Eigen::VectorXd &y) const;

  const Eigen::VectorXd &targets() const { return y_; }  // observation units
  double y_mean() const { return y_mean_; }
  double y_std() const { return y_std_; }
  // Observation rows that are inducing points, in the order chosen.
  const std::vector<size_t> &inducing_rows() const { return inducing_; }
  size_t num_inducing() const { return inducing_.size(); }

  // Titsias's lower bound on log p(y | θ) of the normalised data:
  //   log N(y; 0, Q_ff + Λ) - ½ tr(Λ⁻¹ (K_ff - Q_ff)),
  // at most the exact log marginal likelihood, equal to it when m = n.
  double normalised_variational_bound() const;

 private:
  void build();
  // From B, G, the residuals and the data: B's factor, w and the bound.
  void solve();
  // Rows first.. of the data join G (and B) over the inducing variables;
  // each one the inducing points leave unexplained becomes one.
  void append_rows(Eigen::Index first);
  double tolerance() const;
  // k(x, level) against the inducing variables (m values), normalised units.
  void against_inducing(const double *x, uint32_t level, double *out) const;

  size_t dim_;
  uint32_t num_levels_;
  KernelType kernel_type_;
  SparseOptions options_;
  std::shared_ptr<const Ar1Covariance> covariance_;

  RowMatrix x_;
  std::vector<uint32_t> levels_;
  Eigen::VectorXd y_;  // observation units
  double y_mean_ = 0.0, y_std_ = 1.0;

  std::vector<size_t> inducing_;
  RowMatrix z_;                     // inducing inputs (m × dim)
  std::vector<uint32_t> z_levels_;  // and their levels
  Eigen::MatrixXd luu_;             // lower Cholesky factor of K_uu
  GrownFactor g_;                   // G = K_fu L_uu⁻ᵀ (n × m): what appended() grows
  Eigen::VectorXd residual_;        // k(x_i, x_i) - |G_i|², per observation
  Eigen::MatrixXd b_mat_;           // B = I + Gᵀ Λ⁻¹ G
  double prior_max_ = 0.0;          // the largest prior variance of the build's data
  Eigen::MatrixXd lb_;              // lower Cholesky factor of B
  Eigen::VectorXd w_;               // L_uu⁻ᵀ B⁻¹ b: mean(x) = k_uᵀ w
  double bound_ = 0.0;
};

}  // namespace mfal::model
