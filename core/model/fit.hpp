// Hyperparameter fitting: maximum a posteriori over the packed
// log-hyperparameters (Ar1Hyperparameters::pack) with NLopt's L-BFGS and the
// analytic gradient of likelihood.hpp, from the current hyperparameters (the
// previous optimum) plus the best of a seeded random start set (screened by
// the objective's value); each start runs a short probe and only the best
// continues to convergence (successive halving). Inside bounds, under weak
// priors that keep 2–10-point data sets from collapsing:
//   log ℓ_k   ~ N(log(width_k / 2), 1), below the mean only   ℓ_k ∈ [0.01, 100]·width_k
//   log σ²    ~ N(0, 3²)                                      σ²  ∈ [1e-6, 1e3]
//   log noise ~ N(log 1e-3, 2²), above the mean only          noise ∈ [noise_floor, 1]
//   eta       ~ N(1, 2²)                                      eta ∈ [-10, 10]
// (σ², noise and eta in normalised output units; width_k = the search box's
// extent in dimension k). The one-sided priors penalise only the degenerate
// direction: too-short lengthscales and noise that explains the data away.
// Long lengthscales (a smooth fidelity gap) and the noise floor
// (deterministic simulators) stay free.
#pragma once

#include "model/multifidelity_gp.hpp"

#include <Eigen/Core>

#include <cstdint>

namespace mfal::model {

struct FitOptions {
  unsigned random_starts = 8;     // random candidates, screened by value
  unsigned optimised_starts = 2;  // best candidates optimised, besides the current hyperparameters
  uint64_t seed = 0;
  unsigned probe_evaluations = 30;  // per optimised start; the best one then continues
  unsigned max_evaluations = 150;   // for the best start, probe included
  double relative_tolerance = 1e-4;  // on the log posterior; tighter buys little prediction accuracy
  double noise_floor = 1e-6;
  bool priors = true;
};

struct FitResult {
  double log_posterior = 0.0;            // objective at the optimum (normalised units)
  double log_marginal_likelihood = 0.0;  // normalised units, without the priors
  unsigned evaluations = 0;              // likelihood evaluations, screening included
  unsigned starts = 0;                   // optimised starts that finished
};

// Refits gp's hyperparameters to its data: renormalises the outputs, runs
// every start and keeps the best. A start whose likelihood fails numerically
// is dropped; when all fail, throws sdk::NumericalError and gp keeps its old
// hyperparameters. With no data, returns without changing anything.
FitResult fit_hyperparameters(MultiFidelityGp &gp, const Eigen::VectorXd &box_width, const FitOptions &options = {});

// Bounds of the packed vector used by the fit (exposed for tests).
void hyperparameter_bounds(const Eigen::VectorXd &box_width, uint32_t num_levels, const FitOptions &options,
                           Eigen::VectorXd &lower, Eigen::VectorXd &upper);

}  // namespace mfal::model
