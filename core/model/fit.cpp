#include "model/fit.hpp"

#include "model/likelihood.hpp"

#include <mfal/cpp/errors.hpp>

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace mfal::model {

namespace {

// Gaussian in the packed coordinate, optionally flat on one side of its
// mean: short lengthscales and large noise are what degenerates, while long
// lengthscales (a smooth trend such as a linear fidelity gap) and tiny noise
// (deterministic simulators) are honest answers that must not be penalised.
struct GaussianPrior {
  enum Side { Both, Below, Above };  // which deviations are penalised
  double mean, sd;
  Side side = Both;
  double z(double v) const {
    const double t = (v - mean) / sd;
    return side == Below ? std::min(0.0, t) : side == Above ? std::max(0.0, t) : t;
  }
};

// Prior of every packed coordinate (see fit.hpp).
std::vector<GaussianPrior> make_priors(const Eigen::VectorXd &width, uint32_t q) {
  const size_t d = static_cast<size_t>(width.size());
  std::vector<GaussianPrior> priors(Ar1Hyperparameters::packed_size(d, q));
  for (uint32_t l = 0; l < q; ++l) {
    const size_t base = l * (d + 2);
    priors[base] = {0.0, 3.0};
    for (size_t k = 0; k < d; ++k)
      priors[base + 1 + k] = {std::log(0.5 * width[static_cast<Eigen::Index>(k)]), 1.0, GaussianPrior::Below};
    priors[base + d + 1] = {std::log(1e-3), 2.0, GaussianPrior::Above};
  }
  for (uint32_t l = 1; l < q; ++l) priors[q * (d + 2) + l - 1] = {1.0, 2.0};
  return priors;
}

struct Objective {
  Ar1Likelihood *likelihood;
  const std::vector<GaussianPrior> *priors;  // null: maximum likelihood
  unsigned evaluations = 0;
  bool failed = false;
  nlopt_opt opt = nullptr;
};

double objective(unsigned n, const double *x, double *grad, void *data) {
  auto *obj = static_cast<Objective *>(data);
  ++obj->evaluations;
  double value;
  try {
    value = obj->likelihood->evaluate(x, grad);
  } catch (const std::exception &) {
    obj->failed = true;
    nlopt_force_stop(obj->opt);
    return -HUGE_VAL;
  }
  if (obj->priors) {
    for (unsigned i = 0; i < n; ++i) {
      const GaussianPrior &p = (*obj->priors)[i];
      const double z = p.z(x[i]);
      value -= 0.5 * z * z;
      if (grad) grad[i] -= z / p.sd;
    }
  }
  return value;
}

// A random start in a plausible part of the bounds: σ² ∈ [0.1, 3],
// ℓ ∈ [0.05, 2]·width, noise ∈ [max(floor, 1e-5), 0.1], eta ∈ [0, 2]
// (log-uniform for the positive ones).
Eigen::VectorXd random_start(const Eigen::VectorXd &width, uint32_t q, const FitOptions &options,
                             std::mt19937_64 &rng) {
  const size_t d = static_cast<size_t>(width.size());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto log_uniform = [&](double lo, double hi) { return std::log(lo) + u(rng) * std::log(hi / lo); };
  Eigen::VectorXd x(static_cast<Eigen::Index>(Ar1Hyperparameters::packed_size(d, q)));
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

struct NloptHandle {
  explicit NloptHandle(unsigned n) : opt(nlopt_create(NLOPT_LD_LBFGS, n)) {}
  ~NloptHandle() { nlopt_destroy(opt); }
  nlopt_opt opt;
};

}  // namespace

void hyperparameter_bounds(const Eigen::VectorXd &width, uint32_t q, const FitOptions &options,
                           Eigen::VectorXd &lower, Eigen::VectorXd &upper) {
  const size_t d = static_cast<size_t>(width.size());
  const Eigen::Index n = static_cast<Eigen::Index>(Ar1Hyperparameters::packed_size(d, q));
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
    lower[static_cast<Eigen::Index>(q * (d + 2) + l - 1)] = -10.0;
    upper[static_cast<Eigen::Index>(q * (d + 2) + l - 1)] = 10.0;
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
  Ar1Likelihood likelihood(gp.inputs(), gp.levels(), gp.normalised_targets(), gp.kernel_type(), q);
  const std::vector<GaussianPrior> priors = make_priors(box_width, q);
  Eigen::VectorXd lower, upper;
  hyperparameter_bounds(box_width, q, options, lower, upper);
  const unsigned n = static_cast<unsigned>(lower.size());

  NloptHandle handle(n);
  nlopt_set_lower_bounds(handle.opt, lower.data());
  nlopt_set_upper_bounds(handle.opt, upper.data());
  nlopt_set_ftol_rel(handle.opt, options.relative_tolerance);
  Objective obj{&likelihood, options.priors ? &priors : nullptr};
  obj.opt = handle.opt;
  nlopt_set_max_objective(handle.opt, objective, &obj);

  // Starts: the current hyperparameters (clamped into the bounds), then the
  // best few of the random candidates, screened by their objective value
  // alone (a Cholesky each, a fraction of a gradient evaluation).
  std::vector<Eigen::VectorXd> starts(1, Eigen::VectorXd(n));
  gp.hyperparameters().pack(starts[0].data());
  starts[0] = starts[0].cwiseMax(lower).cwiseMin(upper);
  std::vector<std::pair<double, Eigen::VectorXd>> candidates;
  std::mt19937_64 rng(options.seed);
  for (unsigned s = 0; s < options.random_starts; ++s) {
    Eigen::VectorXd x = random_start(box_width, q, options, rng).cwiseMax(lower).cwiseMin(upper);
    obj.failed = false;
    const double value = objective(n, x.data(), nullptr, &obj);
    if (!obj.failed && std::isfinite(value)) candidates.emplace_back(value, std::move(x));
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const auto &a, const auto &b) { return a.first > b.first; });
  for (size_t s = 0; s < candidates.size() && s < options.optimised_starts; ++s) starts.push_back(candidates[s].second);

  // Successive halving: every start runs a short probe; only the most
  // promising one continues to convergence.
  auto run = [&](Eigen::VectorXd &x, unsigned max_evaluations, double &value) {
    obj.failed = false;
    nlopt_set_force_stop(handle.opt, 0);
    nlopt_set_maxeval(handle.opt, static_cast<int>(max_evaluations));
    value = -HUGE_VAL;
    nlopt_optimize(handle.opt, x.data(), &value);  // x ← the best point seen
    // A start that hit a non-factorisable covariance is dropped; any other
    // stop (tolerance, evaluation limit, roundoff) leaves a usable point.
    return !obj.failed && std::isfinite(value);
  };
  Eigen::VectorXd best;
  double best_value = -HUGE_VAL;
  bool best_converged = false;
  const unsigned probe = std::min(options.probe_evaluations, options.max_evaluations);
  for (Eigen::VectorXd &x : starts) {
    double value;
    const unsigned before = obj.evaluations;
    if (!run(x, probe, value)) continue;
    ++result.starts;
    if (value > best_value) {
      best_value = value;
      best = x;
      best_converged = obj.evaluations - before < probe;
    }
  }
  if (best.size() > 0 && !best_converged) {
    Eigen::VectorXd x = best;
    double value;
    if (run(x, options.max_evaluations - probe, value) && value > best_value) {
      best_value = value;
      best = x;
    }
  }
  result.evaluations = obj.evaluations;
  if (best.size() == 0) throw sdk::NumericalError("fit: every start failed to factorise the covariance");

  Ar1Hyperparameters h = gp.hyperparameters();
  h.unpack(best.data());
  gp.set_hyperparameters(h);
  result.log_posterior = best_value;
  result.log_marginal_likelihood = gp.normalised_log_marginal_likelihood();
  return result;
}

}  // namespace mfal::model
