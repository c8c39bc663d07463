// L-BFGS inside a box (NLopt's LD_LBFGS) that survives evaluations that
// fail numerically. A trial point whose covariance cannot be factorised
// (the function throws sdk::NumericalError) does not end the run: the
// optimiser steps back to the best point seen and restarts there, with fresh
// curvature memory, inside a box around it half as wide as the last (so the
// next trial steps are shorter); once such a run finishes without a failure,
// the search returns to the whole box. At most `max_backtracks` step-backs.
#pragma once

#include <Eigen/Core>

#include <functional>

namespace mfal::model {

// Value at x; fills grad (x's size) unless it is null. Throws
// sdk::NumericalError where it cannot be evaluated.
using BoxObjective = std::function<double(const double *x, double *grad)>;

struct BoxLbfgsSettings {
  unsigned max_evaluations = 150;
  double relative_tolerance = 1e-4;  // on the value
  unsigned max_backtracks = 4;
};

struct BoxLbfgsOutcome {
  double value = 0.0;         // at x; meaningful only when found
  bool found = false;         // some evaluation succeeded
  bool hit_limit = false;     // stopped by max_evaluations, not by convergence
  unsigned evaluations = 0;   // failed ones included
  unsigned backtracks = 0;    // step-backs after a failed evaluation
};

// Maximises f from x (inside [lower, upper]) and leaves x at the best point
// seen. Exceptions other than sdk::NumericalError propagate.
BoxLbfgsOutcome maximise_in_box(const BoxObjective &f, Eigen::VectorXd &x, const Eigen::VectorXd &lower,
                                const Eigen::VectorXd &upper, const BoxLbfgsSettings &settings);

}  // namespace mfal::model
