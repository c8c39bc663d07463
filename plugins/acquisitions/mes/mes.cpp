// Max-value entropy search for minimisation, single- and multi-fidelity:
// Wang & Jegelka 2017 ("Max-value entropy search for efficient Bayesian
// optimization", ICML, eq. 6) and Takeno et al. 2020 ("Multi-fidelity
// Bayesian optimization with max-value entropy search and its
// parallelization", ICML, sec. 3).
//
// prepare: K samples f*_k of the top level's minimum from the Gumbel
// approximation of P[f* > y] = Π_j Φ((mu_j - y)/sd_j) over a seeded
// candidate set (Wang & Jegelka sec. 3.1: fit by the quartiles;
// min_value_gumbel.hpp).
// evaluate(x, i): the information an observation y_i = f_i(x) + noise gives
// about f*, I = H[y_i] - E_{f*} H[y_i | f_top(x) >= f*], averaged over the
// samples (max_value_information.hpp), with rho the correlation of y_i and
// f_top(x) from the model's cross-covariance; divided by cost(i) when
// cost_aware. Derivative-free.
//
// Config: samples (10), candidates (1000), integration_points (32, even),
// cost_aware (true).
#include "candidates.hpp"
#include "config.hpp"
#include "gaussian.hpp"
#include "max_value_information.hpp"
#include "min_value_gumbel.hpp"
#include "negligible_information.hpp"

#include <mfal/plugin.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace mfal::plugins::mes {

using namespace mfal::plugins::acquisition;

class MaxValueEntropySearch : public mfal::sdk::Acquisition {
 public:
  explicit MaxValueEntropySearch(const mfal::sdk::CreateContext &ctx) {
    const Config c(ctx.config_json(), {"samples", "candidates", "integration_points", "cost_aware"});
    num_samples_ = c.count("samples", 10, 1, 10000);
    num_candidates_ = c.count("candidates", 1000, 1, 1000000);
    points_ = c.count("integration_points", 32, 2, 10000);
    cost_aware_ = c.flag("cost_aware", true);
  }

  uint32_t flags() const override { return cost_aware_ ? static_cast<uint32_t>(MFAL_ACQ_COST_AWARE) : 0u; }

  void prepare(const mfal::sdk::ModelView &model, uint64_t seed) override {
    model_ = model;
    const size_t d = model.dim();
    const std::vector<double> cand = top_level_candidates(model, num_candidates_, seed);
    const size_t m = cand.size() / d;
    std::vector<double> mean(m), sd(m);
    double scale = 0.0;
    for (size_t i = 0; i < m; ++i) {
      double v;
      model.predict(&cand[i * d], model.top_level(), mean[i], v);
      sd[i] = std::sqrt(std::max(v, 0.0));
      scale = std::max(scale, sd[i]);
    }
    scale = std::max(scale, 1e-300);
    for (double &s : sd) s = std::max(s, 1e-9 * scale);
    samples_ = sample_min_values(fit_min_gumbel(mean, sd), num_samples_, seed);
  }

  double evaluate(const double *x, uint32_t level, double * /*gradient*/) override {
    double mean_top, var_top;
    model_.predict(x, model_.top_level(), mean_top, var_top);
    return value_at(x, level, mean_top, var_top);
  }

  // The top-level predictions of the whole batch in one model call.
  void evaluate_batch(const double *xs, size_t n, const uint32_t *levels, double *values, double * /*gradients*/,
                      size_t dim) override {
    top_.assign(n, model_.top_level());
    mean_top_.resize(n);
    var_top_.resize(n);
    model_.predict_batch(xs, top_.data(), n, mean_top_.data(), var_top_.data());
    for (size_t i = 0; i < n; ++i) values[i] = value_at(xs + i * dim, levels[i], mean_top_[i], var_top_[i]);
  }

 private:
  // The information gain per unit cost at (x, level), given f_top(x)'s posterior.
  double value_at(const double *x, uint32_t level, double mean_top, double var_top) const {
    const uint32_t top = model_.top_level();
    if (!(var_top > 0.0)) return 0.0;
    double rho2;
    if (level == top) {
      rho2 = var_top / (var_top + model_.noise_variance(top));
    } else {
      double mean_i, var_i, cov;
      model_.predict(x, level, mean_i, var_i);
      model_.cross_covariance(x, level, x, &top, 1, &cov);
      const double denom = var_top * (var_i + model_.noise_variance(level));
      rho2 = denom > 0.0 ? std::min(cov * cov / denom, 1.0) : 0.0;
    }
    const double sd_top = std::sqrt(var_top);
    double total = 0.0;
    for (double f_star : samples_) total += max_value_information((mean_top - f_star) / sd_top, rho2, points_);
    const double gain = information_or_zero(total / static_cast<double>(samples_.size()));
    return cost_aware_ ? gain / model_.cost(level) : gain;
  }

  size_t num_samples_ = 10, num_candidates_ = 1000, points_ = 32;
  bool cost_aware_ = true;
  mfal::sdk::ModelView model_;
  std::vector<double> samples_;
  std::vector<uint32_t> top_;
  std::vector<double> mean_top_, var_top_;
};

}  // namespace mfal::plugins::mes

MFAL_PLUGIN(mfal::plugins::mes::MaxValueEntropySearch, "mes", "1.0.0",
            "Max-value entropy search, single- and multi-fidelity (Wang & Jegelka 2017; Takeno et al. 2020), per unit cost")
