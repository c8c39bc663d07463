// Hyperparameter fitting: maximum a posteriori over the packed
// log-hyperparameters (Ar1Hyperparameters::pack) with NLopt's L-BFGS and the
// analytic gradient of likelihood.hpp, from the current hyperparameters (the
// previous optimum) plus the best of a seeded random start set (screened by
// the objective's value); each start runs up to a probe budget and only the
// best continues (successive halving, off by default); the best may then be
// polished to a tight relative tolerance, so that where the fit stops does
// not depend on the path it took (polish_evaluations). Inside bounds, under weak
// priors that keep 2–10-point data sets from collapsing:
//   log ℓ_k   ~ N(log(width_k / 2), 1), below the mean only   ℓ_k ∈ [0.01, 100]·width_k
//   log σ²    ~ N(0, 3²)                                      σ²  ∈ [1e-6, 1e3]
//   log noise ~ N(log 1e-3, 2²), above the mean only          noise ∈ [noise_floor, 1]
//   eta       ~ N(1, 2²)                                      eta ∈ [-10, 10]
//   slope     ~ N(0, 2²)  (linear level scale only)           slope ∈ [-10, 10]
// (σ², noise and eta in normalised output units; width_k = the search box's
// extent in dimension k). The one-sided priors penalise only the degenerate
// direction: too-short lengthscales and noise that explains the data away.
// Long lengthscales (a smooth fidelity gap) and the noise floor
// (deterministic simulators) stay free.
#pragma once

#include "model/multifidelity_gp.hpp"

#include <Eigen/Core>

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace mfal::model {

// Bound of the linear level scale's slopes (level_scale.hpp), per unit of u.
constexpr double kSlopeBound = 10.0;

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
  // Then the best start may be polished to polish_tolerance (relative), so
  // that the stopping point is the optimum's and not the search path's.
  // Campaigns do (model_step.cpp): their later fits start from paths that
  // split, and at the loose stop alone data 1 ulp apart (the same campaign
  // at another unit of the output) ended up to 2e-3 apart in the
  // hyperparameters. At 1e-8 a rescaled campaign still drifted by 3e-4 of
  // the box (tests/campaign/test_rescale.cpp); at 1e-10 and 1e-12 it agrees
  // to 4e-7. Off by default: where the optimum is flat to rounding (9
  // single-level points in tests/python/test_model.py, the plain-ML
  // Forrester fit in tests/model/test_fit_edges.cpp) the tight stop lands
  // where the data's rounding puts it, and rescaled fits agree worse
  // (6.5e-7 relative in the predictions, 1.8e-5 in a log lengthscale) than
  // the loose stop's, whose paths coincide there. The polish starts with
  // fresh curvature memory, about 3 evaluations per hyperparameter: 43–113
  // on 7-D two-level data, +33–78 % on the fit (bench FitPolished/n).
  double polish_tolerance = 1e-12;
  unsigned polish_evaluations = 0;
  // What campaigns set polish_evaluations to: enough for the 43-113 the
  // polish needs on 7-D two-level data, with room to spare.
  static constexpr unsigned kCampaignPolishEvaluations = 200;
  // Deterministic simulators put the noise on its floor. At 1e-6 the fit
  // on two-level Forrester designs sat there and misfit the data, and the
  // gap process extrapolated that misfit to the box's ends (RMSE 0.606
  // against emukit's 0.052, whose noise runs to 0): tests/model/
  // test_fit_edges.cpp. 1e-11 is as low as a double Cholesky keeps the
  // likelihood at the optimum within 0.01 nats of a long-double reference
  // there (cond(K) ≈ 6e14; at 1e-12, 6e15 and errors of 0.03 nats, and the
  // same data in other units fitted 2 nats apart). Where K + noise cannot
  // be factorised at all, the Cholesky's jitter (cholesky.hpp) stands in.
  double noise_floor = 1e-11;
  bool priors = true;
  // Looked at before every evaluation of the objective (screening, every
  // optimiser iteration, every start and the polish): once true, the fit
  // throws FitStopped within one evaluation and gp keeps its
  // hyperparameters. A Ctrl-C in mfal's own process thus stops a long fit
  // as promptly as a proposal in its worker process.
  const std::atomic<bool> *stop = nullptr;
  // Entry l set: the scale from level l-1 into level l (eta_l, and the
  // linear form's slopes of level l) is fixed at 0, cutting the levels
  // below from it and from every level above (level_cut.hpp).
  std::vector<bool> cut_scale;
};

// A fit broken off by FitOptions::stop: a request, not a failure.
struct FitStopped : std::runtime_error {
  FitStopped() : std::runtime_error("the model fit was stopped") {}
};

// A refit that starts from the previous refit's optimum (the model's
// current hyperparameters) on nearly the same data: that start alone, no
// random candidates, run straight to the polish tolerance (when options
// polish) in one L-BFGS run: a separate polish would start its curvature
// memory afresh. On a
// sparse model's fit subset (fit_subset.hpp), which changes by a row or two
// between refits, 12-160 evaluations against 350-430 for the full start set
// (2,000 points, d = 14; docs/sparse-model.md).
FitOptions from_previous_optimum(FitOptions options);

// Throws FitStopped when options.stop is set and true.
void throw_if_stopped(const FitOptions &options);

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
                           Eigen::VectorXd &lower, Eigen::VectorXd &upper, LevelScale scale = LevelScale::constant);

}  // namespace mfal::model
