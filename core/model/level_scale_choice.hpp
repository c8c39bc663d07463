// Level scale "auto" (level_scale.hpp): both forms are fitted to the same
// data and the linear one is kept only when the Bayesian information
// criterion prefers it, i.e. when its maximised log marginal likelihood
// beats the constant form's by more than ½ k ln n nats (k = its extra
// hyperparameters, d slopes per level above the first; n = observations).
// The linear form nests the constant one (zero slopes), so its likelihood is
// about as high or higher on any data: a plain comparison would nearly
// always pick it. BIC charges each extra parameter ½ ln n, which grows with
// the data as the likelihood gain of a spurious slope does not; a fixed
// threshold (a likelihood-ratio test at 95 %, ½ χ²_k) would not.
#pragma once

#include "model/fit.hpp"

namespace mfal::model {

struct LevelScaleChoice {
  LevelScale chosen = LevelScale::constant;
  double log_likelihood_constant = 0.0;  // at each fit, normalised units
  double log_likelihood_linear = 0.0;    // -inf when the linear fit broke down (or one level: not fitted)
  double margin = 0.0;                   // ½ k ln n: what the linear form must gain
};

// ½ k ln n for the linear form of a `num_levels` model in `dim` dimensions
// on `observations` points.
double linear_scale_margin(size_t dim, uint32_t num_levels, size_t observations);

// The BIC's verdict on two fitted log marginal likelihoods.
LevelScaleChoice choose_level_scale(double log_likelihood_constant, double log_likelihood_linear, size_t dim,
                                    uint32_t num_levels, size_t observations);

// Fits `constant` (a constant-form model with its data) and the same data
// under `linear_form` with the same options, each also from the other's
// optimum, and returns the model kept, fitted (three fits). One level: the constant fit alone. A linear fit that breaks down
// (sdk::NumericalError) leaves the constant one; a constant one that does
// throws, as fit_hyperparameters does.
MultiFidelityGp fit_either_level_scale(const MultiFidelityGp &constant, const LevelScaleForm &linear_form,
                                       const Eigen::VectorXd &box_width, const FitOptions &options,
                                       LevelScaleChoice *choice = nullptr);

}  // namespace mfal::model
