#include "model/fit.hpp"

#include "model/box_lbfgs.hpp"
#include "model/fit_objective.hpp"
#include "model/likelihood.hpp"

#include <mfal/cpp/errors.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace mfal::model {

namespace {

// A random start in a plausible part of the bounds: σ² ∈ [0.1, 3],
// ℓ ∈ [0.05, 2]·width, noise ∈ [max(floor, 1e-5), 0.1], eta ∈ [0, 2]
// (log-uniform for the positive ones).
// The linear form's slopes start at 0 (the constant form's optimum is
// where a varying scale departs from).
Eigen::VectorXd random_start(const Eigen::VectorXd &width, uint32_t q, LevelScale scale, const FitOptions &options,
                             std::mt19937_64 &rng) {
  const size_t d = static_cast<size_t>(width.size());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto log_uniform = [&](double lo, double hi) { return std::log(lo) + u(rng) * std::log(hi / lo); };
  Eigen::VectorXd x = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(Ar1Hyperparameters::packed_size(d, q, scale)));
  for (uint32_t l = 0; l < q; ++l) {
    const Eigen::Index base = static_cast<Eigen::Index>(l * (d + 2));
    x[base] = log_uniform(0.1, 3.0);
    for (size_t k = 0; k < d; ++k) {
      const double w = width[static_cast<Eigen::Index>(k)];
      x[base + 1 + static_cast<Eigen::Index>(k)] = log_uniform(0.05 * w, 2.0 * w);
    }
    x[base + static_cast<Eigen::Index>(d) + 1] = log_uniform(std::max(options.noise_floor, 1e-5), 0.1);
  }
  for (uint32_t l = 1; l < q; ++l) x[static_cast<Eigen::Index>(q * (d + 2) + l - 1)] = 2.0 * u(rng);
  return x;
}

}  // namespace

FitOptions from_previous_optimum(FitOptions options) {
  options.random_starts = 0;
  options.optimised_starts = 0;
  if (options.polish_evaluations > 0) options.relative_tolerance = options.polish_tolerance;
  options.probe_evaluations = options.max_evaluations = options.max_evaluations + options.polish_evaluations;
  options.polish_evaluations = 0;
  return options;
}

void throw_if_stopped(const FitOptions &options) {
  if (options.stop && options.stop->load(std::memory_order_relaxed)) throw FitStopped();
}

void hyperparameter_bounds(const Eigen::VectorXd &width, uint32_t q, const FitOptions &options,
                           Eigen::VectorXd &lower, Eigen::VectorXd &upper, LevelScale scale) {
  const size_t d = static_cast<size_t>(width.size());
  const Eigen::Index n = static_cast<Eigen::Index>(Ar1Hyperparameters::packed_size(d, q, scale));
  lower.resize(n);
  upper.resize(n);
  for (uint32_t l = 0; l < q; ++l) {
    const Eigen::Index base = static_cast<Eigen::Index>(l * (d + 2));
    lower[base] = std::log(1e-6);
    upper[base] = std::log(1e3);
    for (size_t k = 0; k < d; ++k) {
      const double w = width[static_cast<Eigen::Index>(k)];
      lower[base + 1 + static_cast<Eigen::Index>(k)] = std::log(0.01 * w);
      upper[base + 1 + static_cast<Eigen::Index>(k)] = std::log(100.0 * w);
    }
    lower[base + static_cast<Eigen::Index>(d) + 1] = std::log(options.noise_floor);
    upper[base + static_cast<Eigen::Index>(d) + 1] = std::log(1.0);
  }
  for (uint32_t l = 1; l < q; ++l) {
    const auto eta = static_cast<Eigen::Index>(Ar1Hyperparameters::eta_index(d, q, l));
    lower[eta] = -10.0;
    upper[eta] = 10.0;
  }
  for (Eigen::Index i = static_cast<Eigen::Index>(Ar1Hyperparameters::packed_size(d, q)); i < n; ++i) {
    lower[i] = -kSlopeBound;  // rho may change by up to 2·kSlopeBound along a dimension of the box
    upper[i] = kSlopeBound;
  }
  for (uint32_t l = 1; l < q && l < options.cut_scale.size(); ++l) {
    if (!options.cut_scale[l]) continue;
    const auto eta = static_cast<Eigen::Index>(Ar1Hyperparameters::eta_index(d, q, l));
    lower[eta] = upper[eta] = 0.0;
    if (scale == LevelScale::linear)
      for (size_t k = 0; k < d; ++k) {
        const auto slope = static_cast<Eigen::Index>(Ar1Hyperparameters::slope_index(d, q, l, k));
        lower[slope] = upper[slope] = 0.0;
      }
  }
}

FitResult fit_hyperparameters(MultiFidelityGp &gp, const Eigen::VectorXd &box_width, const FitOptions &options) {
  const size_t d = gp.dim();
  const uint32_t q = gp.num_levels();
  if (static_cast<size_t>(box_width.size()) != d) throw sdk::InvalidArgument("fit: box width has the wrong dimension");
  for (Eigen::Index k = 0; k < box_width.size(); ++k)
    if (!(box_width[k] > 0.0) || !std::isfinite(box_width[k])) throw sdk::InvalidArgument("fit: box widths must be positive");
  if (!(options.noise_floor > 0.0 && options.noise_floor < 1.0))
    throw sdk::InvalidArgument("fit: noise floor must lie in (0, 1)");
  FitResult result;
  if (gp.num_observations() == 0) return result;

  gp.renormalise();
  const LevelScale scale = gp.level_scale().kind;
  Ar1Likelihood likelihood(gp.inputs(), gp.levels(), gp.normalised_targets(), gp.kernel_type(), q, gp.level_scale());
  const std::vector<GaussianPrior> priors = make_priors(box_width, q, scale);
  const std::vector<GaussianPrior> *used_priors = options.priors ? &priors : nullptr;
  // A stop request unwinds through the optimiser (box_lbfgs.cpp: NLopt's
  // force_stop, then rethrown) and out of the fit.
  const BoxObjective objective = [&](const double *x, double *grad) {
    throw_if_stopped(options);
    return log_posterior(likelihood, used_priors, x, grad);
  };
  Eigen::VectorXd lower, upper;
  hyperparameter_bounds(box_width, q, options, lower, upper, scale);
  const Eigen::Index n = lower.size();

  // Starts: the current hyperparameters (clamped into the bounds), then the
  // best few of the random candidates, screened by their objective value
  // alone (a Cholesky each, a fraction of a gradient evaluation).
  std::vector<Eigen::VectorXd> starts(1, Eigen::VectorXd(n));
  gp.hyperparameters().pack(starts[0].data());
  starts[0] = starts[0].cwiseMax(lower).cwiseMin(upper);
  std::vector<std::pair<double, Eigen::VectorXd>> candidates;
  std::mt19937_64 rng(options.seed);
  for (unsigned s = 0; s < options.random_starts; ++s) {
    Eigen::VectorXd x = random_start(box_width, q, scale, options, rng).cwiseMax(lower).cwiseMin(upper);
    ++result.evaluations;
    try {
      const double value = objective(x.data(), nullptr);
      if (std::isfinite(value)) candidates.emplace_back(value, std::move(x));
    } catch (const sdk::NumericalError &) {
      // not a candidate
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const auto &a, const auto &b) { return a.first > b.first; });
  for (size_t s = 0; s < candidates.size() && s < options.optimised_starts; ++s) starts.push_back(candidates[s].second);

  // Successive halving: every start runs up to the probe budget; only the
  // most promising one continues. A failed Cholesky steps back inside the
  // run (box_lbfgs.hpp); a start is dropped only when nothing it tried
  // could be evaluated.
  BoxLbfgsSettings settings;
  settings.relative_tolerance = options.relative_tolerance;
  settings.max_evaluations = std::min(options.probe_evaluations, options.max_evaluations);
  Eigen::VectorXd best;
  double best_value = -HUGE_VAL;
  bool best_converged = false;
  for (Eigen::VectorXd &x : starts) {
    const BoxLbfgsOutcome o = maximise_in_box(objective, x, lower, upper, settings);
    result.evaluations += o.evaluations;
    result.backtracks += o.backtracks;
    if (!o.found) continue;
    ++result.starts;
    if (o.value > best_value) {
      best_value = o.value;
      best = x;
      best_converged = !o.hit_limit;
    }
  }
  if (best.size() > 0 && !best_converged && options.max_evaluations > settings.max_evaluations) {
    Eigen::VectorXd x = best;
    settings.max_evaluations = options.max_evaluations - settings.max_evaluations;
    const BoxLbfgsOutcome o = maximise_in_box(objective, x, lower, upper, settings);
    result.evaluations += o.evaluations;
    result.backtracks += o.backtracks;
    if (o.found && o.value > best_value) {
      best_value = o.value;
      best = x;
    }
  }
  // Polish: the best start runs on to the tight tolerance, so where the fit
  // stops depends on the data and not on the path the search took there.
  // At the loose tolerance alone, data 1 ulp apart (the same campaign at
  // another unit of the output) stopped up to 2e-3 apart in the
  // hyperparameters, and every later proposal differed. Off by default
  // (fit.hpp says why).
  if (best.size() > 0 && options.polish_evaluations > 0) {
    Eigen::VectorXd x = best;
    BoxLbfgsSettings polish;
    polish.relative_tolerance = options.polish_tolerance;
    polish.max_evaluations = options.polish_evaluations;
    const BoxLbfgsOutcome o = maximise_in_box(objective, x, lower, upper, polish);
    result.evaluations += o.evaluations;
    result.polish_evaluations = o.evaluations;
    result.backtracks += o.backtracks;
    if (o.found && o.value > best_value) {
      best_value = o.value;
      best = x;
    }
  }
  if (best.size() == 0) throw sdk::NumericalError("fit: every start failed to factorise the covariance");

  Ar1Hyperparameters h = gp.hyperparameters();
  h.unpack(best.data());
  gp.set_hyperparameters(h);
  result.log_posterior = best_value;
  result.log_marginal_likelihood = gp.normalised_log_marginal_likelihood();
  return result;
}

}  // namespace mfal::model
