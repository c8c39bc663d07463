// Whether new data moved the hyperparameters' optimum, judged from one
// evaluation of the fit's objective (fit_objective.hpp) instead of a refit.
// At the last fit's optimum θ* the objective's projected gradient is zero;
// after data are added, the gradient g at θ* (same θ*, new data, new output
// normalisation) is what pulls the optimum away. One Newton step from θ*
// would gain about
//   G = ½ g_Fᵀ H_FF⁻¹ g_F   nats,
// F the free coordinates (not held at a bound by g), H the curvature of the
// negative objective measured at the last fit (forward differences of the
// analytic gradient). H grows with the data, so the last fit's H
// underestimates today's and G errs on the side of refitting. Eigenvalues of
// H below 1 (the curvature of a unit-sd prior on a log-hyperparameter) are
// raised to 1: a direction the data hardly determine then gains at most
// ½ |g|² along it instead of an unbounded amount.
// A refit is worth it when G exceeds a threshold in nats: below 1.92
// (½ χ²₁ at 95 %) the old hyperparameters lie inside the new optimum's
// likelihood-ratio confidence region along every single direction.
#pragma once

#include "model/fit.hpp"
#include "model/multifidelity_gp.hpp"

#include <Eigen/Core>

namespace mfal::model {

// H = -∇²(objective) at gp's hyperparameters (clamped into the fit's
// bounds) on gp's data: one gradient evaluation per packed coordinate.
// Throws sdk::NumericalError when the covariance cannot be factorised there.
Eigen::MatrixXd objective_curvature(const MultiFidelityGp &gp, const Eigen::VectorXd &box_width,
                                    const FitOptions &options);

// G (above) for gp's data at gp's hyperparameters, with the curvature of
// the last fit: one gradient evaluation. +inf when the covariance cannot be
// factorised (the old hyperparameters do not fit the new data at all).
double expected_refit_gain(const MultiFidelityGp &gp, const Eigen::VectorXd &box_width, const FitOptions &options,
                           const Eigen::MatrixXd &curvature);

}  // namespace mfal::model
