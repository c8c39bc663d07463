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
// f_top(x) from the model's joint posterior of the two; divided by cost(i) when
// cost_aware. Derivative-free.
//
// Config: samples (10), candidates (1000), integration_points (12: the
// Gauss-Hermite nodes of the lower level's expectation, 1..200), cost_aware
// (true).
#include "candidates.hpp"
#include "config.hpp"
#include "gaussian.hpp"
#include "max_value_information.hpp"
#include "min_value_gumbel.hpp"
#include "negligible_information.hpp"
#include "predictive.hpp"
#include "quadrature.hpp"

#include <mfal/plugin.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mfal::plugins::mes {

using namespace mfal::plugins::acquisition;

class MaxValueEntropySearch : public mfal::sdk::Acquisition {
 public:
  explicit MaxValueEntropySearch(const mfal::sdk::CreateContext &ctx) {
    const Config c(ctx.config_json(), {"samples", "candidates", "integration_points", "cost_aware"});
    num_samples_ = c.count("samples", 10, 1, 10000);
    num_candidates_ = c.count("candidates", 1000, 1, 1000000);
    rule_ = gauss_hermite(static_cast<int>(c.count("integration_points", 12, 1, 200)));
    cost_aware_ = c.flag("cost_aware", true);
  }

  uint32_t flags() const override { return cost_aware_ ? static_cast<uint32_t>(MFAL_ACQ_COST_AWARE) : 0u; }

  void prepare(const mfal::sdk::ModelView &model, uint64_t seed) override {
    model_ = model;
    const size_t d = model.dim();
    const std::vector<double> cand = top_level_candidates(model, num_candidates_, seed);
    const size_t m = cand.size() / d;
    top_.assign(m, model.top_level());
    candidates_.compute(model, cand.data(), top_.data(), m);  // one batched call: matrix products
    std::vector<double> &sd = candidates_.sd;
    double scale = 1e-300;
    for (double s : sd) scale = std::max(scale, s);
    for (double &s : sd) s = std::max(s, 1e-9 * scale);
    samples_ = sample_min_values(fit_min_gumbel(candidates_.mean, sd), num_samples_, seed);
  }

  double evaluate(const double *x, uint32_t level, double * /*gradient*/) override {
    if (level != model_.top_level()) return lower_level_value(x, level);
    double mean_top, var_top;
    model_.predict(x, level, mean_top, var_top);
    return top_level_value(mean_top, var_top);
  }

  // The top-level points' predictions in one model call; a lower-level
  // point takes one joint call of its own either way.
  void evaluate_batch(const double *xs, size_t n, const uint32_t *levels, double *values, double * /*gradients*/,
                      size_t dim) override {
    const uint32_t top = model_.top_level();
    top_xs_.clear();
    for (size_t i = 0; i < n; ++i)
      if (levels[i] == top) top_xs_.insert(top_xs_.end(), xs + i * dim, xs + (i + 1) * dim);
    const size_t m = top_xs_.size() / std::max<size_t>(dim, 1);
    top_.assign(m, top);
    mean_top_.resize(m);
    var_top_.resize(m);
    if (m > 0) model_.predict_batch(top_xs_.data(), top_.data(), m, mean_top_.data(), var_top_.data());
    for (size_t i = 0, t = 0; i < n; ++i) {
      if (levels[i] == top) {
        values[i] = top_level_value(mean_top_[t], var_top_[t]);
        ++t;
      } else {
        values[i] = lower_level_value(xs + i * dim, levels[i]);
      }
    }
  }

 private:
  // An observation of the top level itself: rho² = var / (var + noise).
  double top_level_value(double mean_top, double var_top) const {
    const uint32_t top = model_.top_level();
    return value_at(top, mean_top, var_top, var_top / (var_top + model_.noise_variance(top)));
  }

  // A lower level: f_top(x) and f_level(x) from one joint posterior (one
  // pair of kernel vectors and one two-column solve, where predict twice
  // plus cross_covariance took four of each).
  double lower_level_value(const double *x, uint32_t level) {
    const uint32_t levels[2] = {level, model_.top_level()};
    const size_t d = model_.dim();
    pair_.assign(x, x + d);
    pair_.insert(pair_.end(), x, x + d);
    double mean[2], cov[4];
    model_.joint(pair_.data(), levels, 2, mean, cov);
    const double var_top = cov[3], denom = var_top * (cov[0] + model_.noise_variance(level));
    const double rho2 = denom > 0.0 ? std::min(cov[1] * cov[1] / denom, 1.0) : 0.0;
    return value_at(level, mean[1], var_top, rho2);
  }

  // The information gain per unit cost at level, given f_top(x)'s posterior
  // and the squared correlation of the observation with f_top(x).
  double value_at(uint32_t level, double mean_top, double var_top, double rho2) const {
    if (!(var_top > 0.0)) return 0.0;
    const double sd_top = std::sqrt(var_top);
    double total = 0.0;
    for (double f_star : samples_) total += max_value_information((mean_top - f_star) / sd_top, rho2, rule_);
    const double gain = information_or_zero(total / static_cast<double>(samples_.size()));
    return cost_aware_ ? gain / model_.cost(level) : gain;
  }

  size_t num_samples_ = 10, num_candidates_ = 1000;
  Quadrature rule_;
  bool cost_aware_ = true;
  mfal::sdk::ModelView model_;
  std::vector<double> samples_;
  BatchPredictive candidates_;
  std::vector<uint32_t> top_;
  std::vector<double> mean_top_, var_top_, top_xs_, pair_;
};

}  // namespace mfal::plugins::mes

MFAL_PLUGIN(mfal::plugins::mes::MaxValueEntropySearch, "mes", "1.0.0",
            "Max-value entropy search, single- and multi-fidelity (Wang & Jegelka 2017; Takeno et al. 2020), per unit cost")
