#include "model/model_api.hpp"

#include <mfal/cpp/errors.hpp>

#include <algorithm>
#include <cmath>

// The opaque handle of the C table is the HostModel itself.
namespace {

using mfal::model::HostModel;

const HostModel &self(const mfal_model *m) { return *reinterpret_cast<const HostModel *>(m); }

void require(bool ok, const char *what) {
  if (!ok) throw mfal::sdk::InvalidArgument(std::string(what) + " is NULL");
}

size_t api_dim(const mfal_model *m) { return self(m).surrogate().dim(); }
uint32_t api_num_levels(const mfal_model *m) { return self(m).surrogate().num_levels(); }

double api_cost(const mfal_model *m, uint32_t level) {
  const auto &costs = self(m).costs();
  return level < costs.size() ? costs[level] : NAN;
}

void api_bounds(const mfal_model *m, double *lower, double *upper) {
  const HostModel &h = self(m);
  if (lower) std::copy(h.lower().begin(), h.lower().end(), lower);
  if (upper) std::copy(h.upper().begin(), h.upper().end(), upper);
}

size_t api_num_observations(const mfal_model *m) { return self(m).surrogate().num_observations(); }

mfal_status api_observation(const mfal_model *m, size_t i, double *x, uint32_t *level, double *y) {
  return self(m).guarded([&] {
    require(x && level && y, "an output pointer");
    self(m).surrogate().observation(i, x, *level, *y);
  });
}

mfal_status api_predict(const mfal_model *m, const double *x, uint32_t level, double *mean, double *var,
                        double *grad_mean, double *grad_var) {
  return self(m).guarded([&] {
    require(x && mean && var, "x, out_mean or out_var");
    self(m).surrogate().predict(x, level, *mean, *var, grad_mean, grad_var);
  });
}

mfal_status api_joint(const mfal_model *m, const double *xs, const uint32_t *levels, size_t n, double *mean,
                      double *cov) {
  return self(m).guarded([&] {
    if (n == 0) return;
    require(xs && levels && mean && cov, "xs, levels, out_mean or out_cov");
    self(m).surrogate().joint(xs, levels, n, mean, cov);
  });
}

mfal_status api_cross_covariance(const mfal_model *m, const double *x, uint32_t level, const double *xs,
                                 const uint32_t *levels, size_t n, double *cov, double *grad) {
  return self(m).guarded([&] {
    require(x != nullptr, "x");
    if (n == 0) return;
    require(xs && levels && cov, "xs, levels or out_cov");
    self(m).surrogate().cross_covariance(x, level, xs, levels, n, cov, grad);
  });
}

mfal_status api_sample(const mfal_model *m, const double *xs, const uint32_t *levels, size_t n,
                       size_t num_samples, uint64_t seed, double *out) {
  return self(m).guarded([&] {
    if (n == 0 || num_samples == 0) return;
    require(xs && levels && out, "xs, levels or out");
    self(m).surrogate().sample(xs, levels, n, num_samples, seed, out);
  });
}

mfal_status api_incumbent(const mfal_model *m, double *x, double *mean) {
  return self(m).guarded([&] {
    require(x && mean, "out_x or out_mean");
    if (!mfal::model::find_incumbent(self(m).surrogate(), x, *mean))
      throw mfal::sdk::StateError("no observation on the top level yet");
  });
}

// The table returns NaN for a level out of range (no status to report it).
double api_noise_variance(const mfal_model *m, uint32_t level) {
  const HostModel &h = self(m);
  if (level >= h.surrogate().num_levels()) return NAN;
  try {
    return h.surrogate().noise_variance(level);
  } catch (...) {
    return NAN;
  }
}

const char *api_last_error(const mfal_model *m) { return self(m).last_error(); }

size_t api_num_confirmed(const mfal_model *m) { return self(m).confirmed().y.size(); }

mfal_status api_confirmed(const mfal_model *m, size_t i, double *x, double *y) {
  return self(m).guarded([&] {
    require(x && y, "out_x or out_y");
    const auto &c = self(m).confirmed();
    if (i >= c.y.size())
      throw mfal::sdk::InvalidArgument("confirmed counterexample " + std::to_string(i) + " of " +
                                       std::to_string(c.y.size()));
    std::copy(c.x[i].begin(), c.x[i].end(), x);
    *y = c.y[i];
  });
}

double api_distinct_tolerance(const mfal_model *m) { return self(m).confirmed().distinct_tolerance; }

mfal_status api_predict_batch(const mfal_model *m, const double *xs, const uint32_t *levels, size_t n, double *mean,
                              double *var) {
  return self(m).guarded([&] {
    if (n == 0) return;
    require(xs && levels && mean && var, "xs, levels, out_mean or out_var");
    self(m).surrogate().predict_batch(xs, levels, n, mean, var);
  });
}

mfal_status api_cross_covariance_batch(const mfal_model *m, const double *xs, const uint32_t *levels, size_t n,
                                       const double *rs, const uint32_t *rs_levels, size_t r, double *cov) {
  return self(m).guarded([&] {
    if (n == 0 || r == 0) return;
    require(xs && levels && rs && rs_levels && cov, "xs, levels, rs, rs_levels or out_cov");
    self(m).surrogate().cross_covariance_batch(xs, levels, n, rs, rs_levels, r, cov);
  });
}

}  // namespace

namespace mfal::model {

HostModel::HostModel(std::shared_ptr<const Surrogate> surrogate, std::vector<double> costs,
                     std::vector<double> lower, std::vector<double> upper, ConfirmedSet confirmed)
    : surrogate_(std::move(surrogate)), costs_(std::move(costs)), lower_(std::move(lower)), upper_(std::move(upper)),
      confirmed_(std::move(confirmed)), api_{} {
  if (!surrogate_) throw sdk::InvalidArgument("host model: no surrogate");
  if (costs_.size() != surrogate_->num_levels())
    throw sdk::InvalidArgument("host model: " + std::to_string(costs_.size()) + " costs for " +
                               std::to_string(surrogate_->num_levels()) + " levels");
  for (double c : costs_)
    if (!(c > 0.0) || !std::isfinite(c)) throw sdk::InvalidArgument("host model: costs must be positive");
  if (lower_.size() != surrogate_->dim() || upper_.size() != surrogate_->dim())
    throw sdk::InvalidArgument("host model: bounds do not match the dimension");
  for (size_t k = 0; k < lower_.size(); ++k)
    if (!(lower_[k] < upper_[k])) throw sdk::InvalidArgument("host model: empty box in dimension " + std::to_string(k));
  if (confirmed_.x.size() != confirmed_.y.size())
    throw sdk::InvalidArgument("host model: confirmed counterexamples need one robustness each");
  for (const auto &x : confirmed_.x)
    if (x.size() != lower_.size()) throw sdk::InvalidArgument("host model: a confirmed counterexample has the wrong dimension");
  if (!(confirmed_.distinct_tolerance >= 0.0)) throw sdk::InvalidArgument("host model: negative distinct tolerance");

  api_.struct_size = MFAL_STRUCT_SIZE(mfal_model_api, cross_covariance_batch);
  api_.model = reinterpret_cast<mfal_model *>(this);
  api_.dim = api_dim;
  api_.num_levels = api_num_levels;
  api_.cost = api_cost;
  api_.bounds = api_bounds;
  api_.num_observations = api_num_observations;
  api_.observation = api_observation;
  api_.predict = api_predict;
  api_.joint = api_joint;
  api_.cross_covariance = api_cross_covariance;
  api_.sample = api_sample;
  api_.incumbent = api_incumbent;
  api_.noise_variance = api_noise_variance;
  api_.last_error = api_last_error;
  api_.num_confirmed = api_num_confirmed;  // since 1.1
  api_.confirmed = api_confirmed;
  api_.distinct_tolerance = api_distinct_tolerance;
  api_.predict_batch = api_predict_batch;  // since 1.2
  api_.cross_covariance_batch = api_cross_covariance_batch;
}

// A copy per thread: the shared message may be rewritten by another thread
// the moment the lock is released, so its c_str() must not escape. The text
// stays valid until this thread's next last_error call.
const char *HostModel::last_error() const {
  thread_local std::string copy;
  std::lock_guard<std::mutex> lock(error_mutex_);
  copy = last_error_;
  return copy.c_str();
}

}  // namespace mfal::model
