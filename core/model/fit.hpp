// Hyperparameter fitting: maximum a posteriori over the packed
// log-hyperparameters (Ar1Hyperparameters::pack) with NLopt's L-BFGS and the
// analytic gradient of likelihood.hpp, from the current hyperparameters (the
// previous optimum) plus the best of a seeded random start set (screened by
// the objective's value); each start runs up to a probe budget and only the
// best continues (successive halving, off by default); the best is then
// polished to a tight relative tolerance, so that where the fit stops does
// not depend on the path it took (polish_tolerance). Inside bounds, under weak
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
  // Per optimised start; the best one then continues to max_evaluations
  // (successive halving). By default every start runs to convergence: with a
  // 30-evaluation probe, the start ahead after the probe was often not the
  // one that converged highest (two-level Forrester, 18 points: 2.5 nats
  // short of the likelihood's maximum).
  unsigned probe_evaluations = 150;
  unsigned max_evaluations = 150;   // for the best start, probe included
  double relative_tolerance = 1e-4;  // on the log posterior, for every start; tighter buys little prediction accuracy
  // Then, under the priors (fit.cpp says why not without), the best start
  // is polished to this relative tolerance (0 evaluations: no polish), so
  // that the stopping point is the optimum's and not the search path's. At 1e-8 a rescaled campaign (tests/campaign/
  // test_rescale.cpp) still drifted by 3e-4 of the box; at 1e-10 and 1e-12
  // it agrees to 4e-7. The polish starts with fresh curvature memory, so it
  // costs about 3 evaluations per hyperparameter: 43–113 on 7-D two-level
  // data (bench Fit/n, Refit/n), +33–78 % on the fit.
  double polish_tolerance = 1e-12;
  unsigned polish_evaluations = 200;
  double noise_floor = 1e-6;
  bool priors = true;
};

struct FitResult {
  double log_posterior = 0.0;            // objective at the optimum (normalised units)
  double log_marginal_likelihood = 0.0;  // normalised units, without the priors
  unsigned evaluations = 0;              // likelihood evaluations, screening included
  unsigned starts = 0;                   // optimised starts that finished
  unsigned backtracks = 0;               // step-backs after a failed Cholesky (box_lbfgs.hpp)
  unsigned polish_evaluations = 0;       // of evaluations, those of the polish
};

// Refits gp's hyperparameters to its data: renormalises the outputs, runs
// every start and keeps the best. A trial point whose covariance cannot be
// factorised makes its start step back (box_lbfgs.hpp); a start none of whose
// points could be evaluated is dropped; when all are, throws sdk::NumericalError and gp keeps its old
// hyperparameters. With no data, returns without changing anything.
FitResult fit_hyperparameters(MultiFidelityGp &gp, const Eigen::VectorXd &box_width, const FitOptions &options = {});

// Bounds of the packed vector used by the fit (exposed for tests).
void hyperparameter_bounds(const Eigen::VectorXd &box_width, uint32_t num_levels, const FitOptions &options,
                           Eigen::VectorXd &lower, Eigen::VectorXd &upper);

}  // namespace mfal::model
