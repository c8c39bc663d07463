// Posterior mean and standard deviation at one point, with their gradients
// from the model's predict gradients (dsd = dvar / (2 sd)), or at a batch
// of points without gradients. Header-only.
#pragma once

#include <mfal/cpp/model_view.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mfal::plugins::acquisition {

struct Predictive {
  double mean = 0.0, sd = 0.0;
  std::vector<double> grad_mean, grad_sd;  // filled only when asked for

  void compute(const mfal::sdk::ModelView &model, const double *x, uint32_t level, bool with_gradient) {
    double var;
    grad_mean.resize(model.dim());
    grad_sd.resize(model.dim());
    model.predict(x, level, mean, var, with_gradient ? grad_mean.data() : nullptr,
                  with_gradient ? grad_sd.data() : nullptr);
    sd = std::sqrt(std::max(var, 0.0));
    if (with_gradient)
      for (double &g : grad_sd) g = sd > 0.0 ? g / (2.0 * sd) : 0.0;
  }
};

// Mean and standard deviation at n points through the model's batched
// predictions (one call; matrix products on a 1.2 host).
struct BatchPredictive {
  std::vector<double> mean, sd;

  void compute(const mfal::sdk::ModelView &model, const double *xs, const uint32_t *levels, size_t n) {
    mean.resize(n);
    sd.resize(n);
    model.predict_batch(xs, levels, n, mean.data(), sd.data());
    for (double &s : sd) s = std::sqrt(std::max(s, 0.0));
  }
};

// f_level(x) and f_top(x) at one x, jointly, from one joint call: one pair
// of kernel vectors (the host shares their kernel values) and one
// two-column solve, where predict at both levels plus cross_covariance
// take four of each.
struct LevelAndTop {
  double mean_level = 0.0, mean_top = 0.0, var_level = 0.0, var_top = 0.0, cov = 0.0;

  void compute(const mfal::sdk::ModelView &model, const double *x, uint32_t level) {
    const size_t d = model.dim();
    pair_.assign(x, x + d);
    pair_.insert(pair_.end(), x, x + d);
    const uint32_t levels[2] = {level, model.top_level()};
    double mean[2], c[4];
    model.joint(pair_.data(), levels, 2, mean, c);
    mean_level = mean[0];
    mean_top = mean[1];
    var_level = c[0];
    cov = c[1];
    var_top = c[3];
  }

 private:
  std::vector<double> pair_;  // x twice
};

}  // namespace mfal::plugins::acquisition
