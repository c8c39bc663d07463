// mfal C++ plugin helper — a C++ view of the host model API. Every call
// throws mfal::sdk::Error carrying the host's status and message on failure.
#pragma once

#include <mfal/model.h>
#include <mfal/cpp/errors.hpp>

#include <string>
#include <vector>

namespace mfal::sdk {

class ModelView {
 public:
  ModelView() = default;
  explicit ModelView(const mfal_model_api *api) : api_(api) {
    if (!api || api->struct_size < MFAL_STRUCT_SIZE(mfal_model_api, last_error))
      throw InvalidArgument("model API table is missing or too old");
  }
  bool valid() const { return api_ != nullptr; }

  size_t dim() const { return api_->dim(api_->model); }
  uint32_t num_levels() const { return api_->num_levels(api_->model); }
  uint32_t top_level() const { return num_levels() - 1; }
  double cost(uint32_t level) const { return api_->cost(api_->model, level); }
  double noise_variance(uint32_t level) const { return api_->noise_variance(api_->model, level); }
  void bounds(std::vector<double> &lower, std::vector<double> &upper) const {
    lower.resize(dim());
    upper.resize(dim());
    api_->bounds(api_->model, lower.data(), upper.data());
  }
  size_t num_observations() const { return api_->num_observations(api_->model); }
  // x resized to dim().
  void observation(size_t i, std::vector<double> &x, uint32_t &level, double &y) const {
    x.resize(dim());
    check(api_->observation(api_->model, i, x.data(), &level, &y));
  }
  // grad_mean / grad_var may be null (dim() slots each otherwise).
  void predict(const double *x, uint32_t level, double &mean, double &var, double *grad_mean = nullptr,
               double *grad_var = nullptr) const {
    check(api_->predict(api_->model, x, level, &mean, &var, grad_mean, grad_var));
  }
  // xs: n x dim row-major; mean n, cov n x n row-major.
  void joint(const double *xs, const uint32_t *levels, size_t n, double *mean, double *cov) const {
    check(api_->joint(api_->model, xs, levels, n, mean, cov));
  }
  void cross_covariance(const double *x, uint32_t level, const double *xs, const uint32_t *levels, size_t n,
                        double *cov, double *grad = nullptr) const {
    check(api_->cross_covariance(api_->model, x, level, xs, levels, n, cov, grad));
  }
  void sample(const double *xs, const uint32_t *levels, size_t n, size_t num_samples, uint64_t seed,
              double *out) const {
    check(api_->sample(api_->model, xs, levels, n, num_samples, seed, out));
  }
  // Since 1.1: whether the host serves the confirmed counterexamples.
  bool has_confirmed() const { return api_->struct_size >= MFAL_STRUCT_SIZE(mfal_model_api, distinct_tolerance); }
  // 0 on a 1.0 host (check has_confirmed to tell "none yet" from "not served").
  size_t num_confirmed() const { return has_confirmed() ? api_->num_confirmed(api_->model) : 0; }
  // x resized to dim().
  void confirmed(size_t i, std::vector<double> &x, double &y) const {
    if (!has_confirmed()) throw StateError("model: the host (ABI 1.0) serves no confirmed counterexamples");
    x.resize(dim());
    check(api_->confirmed(api_->model, i, x.data(), &y));
  }
  // 0 on a 1.0 host.
  double distinct_tolerance() const { return has_confirmed() ? api_->distinct_tolerance(api_->model) : 0.0; }
  // Since 1.2: batched forms. On an older host (no batch entries in the
  // table) they fall back to one predict / cross_covariance per point.
  bool has_batch() const {
    return api_->struct_size >= MFAL_STRUCT_SIZE(mfal_model_api, cross_covariance_batch) && api_->predict_batch &&
           api_->cross_covariance_batch;
  }
  // xs: n x dim row-major; mean, var: n each.
  void predict_batch(const double *xs, const uint32_t *levels, size_t n, double *mean, double *var) const {
    if (has_batch()) return check(api_->predict_batch(api_->model, xs, levels, n, mean, var));
    for (size_t i = 0; i < n; ++i) predict(xs + i * dim(), levels[i], mean[i], var[i]);
  }
  // cov: n x r row-major, row i = cross_covariance(xs[i], levels[i], rs, rs_levels, r).
  void cross_covariance_batch(const double *xs, const uint32_t *levels, size_t n, const double *rs,
                              const uint32_t *rs_levels, size_t r, double *cov) const {
    if (has_batch()) return check(api_->cross_covariance_batch(api_->model, xs, levels, n, rs, rs_levels, r, cov));
    for (size_t i = 0; i < n; ++i) cross_covariance(xs + i * dim(), levels[i], rs, rs_levels, r, cov + i * r);
  }
  // Returns false when there is no top-level observation yet.
  bool incumbent(std::vector<double> &x, double &mean) const {
    x.resize(dim());
    mfal_status st = api_->incumbent(api_->model, x.data(), &mean);
    if (st == MFAL_ERR_STATE) return false;
    check(st);
    return true;
  }

 private:
  void check(mfal_status st) const {
    if (st != MFAL_OK) throw Error(st, std::string("model: ") + api_->last_error(api_->model));
  }
  const mfal_model_api *api_ = nullptr;
};

}  // namespace mfal::sdk
