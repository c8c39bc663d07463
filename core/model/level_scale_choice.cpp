#include "model/level_scale_choice.hpp"

#include <mfal/cpp/errors.hpp>

#include <algorithm>
#include <cmath>

namespace mfal::model {

double linear_scale_margin(size_t dim, uint32_t num_levels, size_t observations) {
  const double extra = static_cast<double>(num_levels > 0 ? num_levels - 1 : 0) * static_cast<double>(dim);
  return 0.5 * extra * std::log(static_cast<double>(std::max<size_t>(observations, 1)));
}

LevelScaleChoice choose_level_scale(double log_likelihood_constant, double log_likelihood_linear, size_t dim,
                                    uint32_t num_levels, size_t observations) {
  LevelScaleChoice c;
  c.log_likelihood_constant = log_likelihood_constant;
  c.log_likelihood_linear = log_likelihood_linear;
  c.margin = linear_scale_margin(dim, num_levels, observations);
  // Strictly more: ties (one level, k = 0) stay with the simpler form.
  if (num_levels > 1 && log_likelihood_linear - log_likelihood_constant > c.margin) c.chosen = LevelScale::linear;
  return c;
}

namespace {
// h's kernels, noise and eta in `form` (slopes 0, or dropped).
Ar1Hyperparameters in_form(const Ar1Hyperparameters &h, const LevelScaleForm &form) {
  Ar1Hyperparameters out(h.kernels.front().type(), h.dim(), h.num_levels(), form);
  out.kernels = h.kernels;
  out.noise = h.noise;
  out.eta = h.eta;
  return out;
}
}  // namespace

MultiFidelityGp fit_either_level_scale(const MultiFidelityGp &constant, const LevelScaleForm &linear_form,
                                       const Eigen::VectorXd &box_width, const FitOptions &options,
                                       LevelScaleChoice *choice) {
  if (constant.level_scale().kind != LevelScale::constant || linear_form.kind != LevelScale::linear)
    throw sdk::InvalidArgument("fit_either_level_scale: expected a constant-form model and a linear form");
  MultiFidelityGp fitted = constant;
  FitResult c = fit_hyperparameters(fitted, box_width, options);
  const size_t n = constant.num_observations();
  double linear_likelihood = -HUGE_VAL;
  MultiFidelityGp linear(constant.dim(), constant.num_levels(), constant.kernel_type(), linear_form);
  if (constant.num_levels() > 1 && n > 0) {
    // Each fit also starts from the other's optimum (the linear one from the
    // constant one with zero slopes, which it contains; the constant one
    // again from the linear one without its slopes), so that the verdict
    // compares the two forms and not where each fit's random starts fell:
    // on one data set a constant fit alone stopped 1.9 nats short and the
    // linear form looked 2.1 nats better on data with a constant scale.
    linear.set_hyperparameters(in_form(fitted.hyperparameters(), linear_form));
    linear.set_data(constant.inputs(), constant.levels(), constant.targets());
    try {
      linear_likelihood = fit_hyperparameters(linear, box_width, options).log_marginal_likelihood;
      MultiFidelityGp again = constant;
      again.set_hyperparameters(in_form(linear.hyperparameters(), constant.level_scale()));
      const FitResult a = fit_hyperparameters(again, box_width, options);
      if (a.log_posterior > c.log_posterior) {
        c = a;
        fitted = std::move(again);
      }
    } catch (const sdk::NumericalError &) {
      linear_likelihood = -HUGE_VAL;  // the constant form stands
    }
  }
  const LevelScaleChoice chosen =
      choose_level_scale(c.log_marginal_likelihood, linear_likelihood, constant.dim(), constant.num_levels(), n);
  if (choice) *choice = chosen;
  return chosen.chosen == LevelScale::linear ? linear : fitted;
}

}  // namespace mfal::model
