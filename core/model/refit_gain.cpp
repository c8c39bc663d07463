#include "model/refit_gain.hpp"

#include "model/fit_objective.hpp"
#include "model/likelihood.hpp"

#include <mfal/cpp/errors.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <vector>

namespace mfal::model {

namespace {

// The fit's objective on gp's data, with its bounds and its start (gp's
// hyperparameters clamped into the bounds, as fit_hyperparameters starts).
struct Objective {
  Ar1Likelihood likelihood;
  std::vector<GaussianPrior> priors;
  bool use_priors;
  const FitOptions &options;
  Eigen::VectorXd lower, upper, at;

  Objective(const MultiFidelityGp &gp, const Eigen::VectorXd &width, const FitOptions &o)
      : likelihood(gp.inputs(), gp.levels(), gp.normalised_targets(), gp.kernel_type(), gp.num_levels(),
                   gp.level_scale()),
        priors(make_priors(width, gp.num_levels(), gp.level_scale().kind)), use_priors(o.priors), options(o) {
    hyperparameter_bounds(width, gp.num_levels(), o, lower, upper, gp.level_scale().kind);
    at.resize(lower.size());
    gp.hyperparameters().pack(at.data());
    at = at.cwiseMax(lower).cwiseMin(upper);
  }
  Eigen::VectorXd gradient(const Eigen::VectorXd &x) {
    throw_if_stopped(options);  // a curvature takes one gradient per hyperparameter
    Eigen::VectorXd g(x.size());
    log_posterior(likelihood, use_priors ? &priors : nullptr, x.data(), g.data());
    return g;
  }
};

constexpr double kCurvatureFloor = 1.0;  // see refit_gain.hpp
constexpr double kStep = 1e-4;           // forward-difference step in the log coordinates

}  // namespace

Eigen::MatrixXd objective_curvature(const MultiFidelityGp &gp, const Eigen::VectorXd &width, const FitOptions &o) {
  Objective f(gp, width, o);
  const Eigen::Index p = f.at.size();
  const Eigen::VectorXd g0 = f.gradient(f.at);
  Eigen::MatrixXd h(p, p);
  for (Eigen::Index k = 0; k < p; ++k) {
    // Step into the box, so a coordinate at its upper bound is differenced inside.
    const double step = f.at[k] + kStep <= f.upper[k] ? kStep : -kStep;
    Eigen::VectorXd x = f.at;
    x[k] += step;
    h.col(k) = -(f.gradient(x) - g0) / step;
  }
  return 0.5 * (h + h.transpose());
}

double expected_refit_gain(const MultiFidelityGp &gp, const Eigen::VectorXd &width, const FitOptions &o,
                           const Eigen::MatrixXd &curvature) {
  Objective f(gp, width, o);
  Eigen::VectorXd g;
  try {
    g = f.gradient(f.at);
  } catch (const sdk::NumericalError &) {
    return HUGE_VAL;
  }
  if (!g.allFinite()) return HUGE_VAL;
  // Free coordinates: those the ascent direction does not push through a bound.
  std::vector<Eigen::Index> free;
  for (Eigen::Index k = 0; k < g.size(); ++k) {
    const bool held = (f.at[k] <= f.lower[k] && g[k] < 0.0) || (f.at[k] >= f.upper[k] && g[k] > 0.0);
    if (!held) free.push_back(k);
  }
  const Eigen::Index m = static_cast<Eigen::Index>(free.size());
  if (m == 0) return 0.0;
  Eigen::MatrixXd hf(m, m);
  Eigen::VectorXd gf(m);
  for (Eigen::Index a = 0; a < m; ++a) {
    gf[a] = g[free[static_cast<size_t>(a)]];
    for (Eigen::Index b = 0; b < m; ++b) hf(a, b) = curvature(free[static_cast<size_t>(a)], free[static_cast<size_t>(b)]);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(hf);
  const Eigen::VectorXd projected = eig.eigenvectors().transpose() * gf;
  double gain = 0.0;
  for (Eigen::Index i = 0; i < m; ++i)
    gain += 0.5 * projected[i] * projected[i] / std::max(eig.eigenvalues()[i], kCurvatureFloor);
  return gain;
}

}  // namespace mfal::model
