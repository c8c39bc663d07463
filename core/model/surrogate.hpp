// What the search needs from a model of the robustness over the fidelity
// levels, in observation units. The host model API (model_api.hpp) serves
// any Surrogate to acquisitions, so a combination of several models (one per
// specification predicate, joined by the formula's min/max tree) can stand
// in for a single GP later.
//
// Every method is const and safe to call from several threads at once.
// Invalid arguments (level out of range, non-finite x) throw
// mfal::sdk::InvalidArgument; numerical failures mfal::sdk::NumericalError.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mfal::model {

class Surrogate {
 public:
  virtual ~Surrogate() = default;

  virtual size_t dim() const = 0;
  virtual uint32_t num_levels() const = 0;

  virtual size_t num_observations() const = 0;
  // x receives dim() values.
  virtual void observation(size_t i, double *x, uint32_t &level, double &y) const = 0;
  // Noise variance of one observation at `level`.
  virtual double noise_variance(uint32_t level) const = 0;

  // Posterior mean and variance of the latent function at (x, level);
  // grad_mean / grad_var (dim() values) may be null.
  virtual void predict(const double *x, uint32_t level, double &mean, double &var, double *grad_mean,
                       double *grad_var) const = 0;
  // predict's mean alone, bit for bit; a GP overrides it to skip the
  // variance's triangular solves (O(n) or O(m) work, not O(n²) or O(m²)).
  virtual double posterior_mean(const double *x, uint32_t level) const;
  // Joint posterior of n points (xs: n × dim row-major): mean (n), cov (n × n row-major).
  virtual void joint(const double *xs, const uint32_t *levels, size_t n, double *mean, double *cov) const = 0;
  // Posterior covariance of (x, level) with n points: cov (n); grad (n × dim
  // row-major, may be null) receives ∂cov_j/∂x.
  virtual void cross_covariance(const double *x, uint32_t level, const double *xs, const uint32_t *levels,
                                size_t n, double *cov, double *grad) const = 0;
  // num_samples joint posterior draws at the n points (out: num_samples × n
  // row-major), deterministic for a seed. The default factorises joint().
  virtual void sample(const double *xs, const uint32_t *levels, size_t n, size_t num_samples, uint64_t seed,
                      double *out) const;

  // Batched forms (the host model API's predict_batch and
  // cross_covariance_batch): mean and var (n each) at n points; cov (n × r
  // row-major) of n points with r points. The defaults call predict /
  // cross_covariance per point; a GP overrides them with matrix products.
  virtual void predict_batch(const double *xs, const uint32_t *levels, size_t n, double *mean, double *var) const;
  virtual void cross_covariance_batch(const double *xs, const uint32_t *levels, size_t n, const double *rs,
                                      const uint32_t *rs_levels, size_t r, double *cov) const;
};

// The observed top-level point with the lowest posterior mean: x (dim()
// values) and its mean. Returns false when no top-level observation exists.
bool find_incumbent(const Surrogate &model, double *x, double &mean);

}  // namespace mfal::model
