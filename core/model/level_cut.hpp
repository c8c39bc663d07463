// Cutting a lower level from the top level by held-out sign agreement
// (model.level_cut "sign"). The AR1 fit learns how far to follow a cheap
// level from the likelihood of all the data; with a handful of top-level
// runs it keeps following a level whose counterexamples are mostly spurious,
// and the top level's posterior then points where that level fails. What a
// falsifier needs from a level is the top level's sign, and the data say
// how well the level tells it: at each top-level observation, the level's
// own prediction from the lower levels' data alone (the top level's held
// out), under hyperparameters fitted to those data alone (the full fit's
// level kernels move with every top-level run, and a verdict taken under
// them flipped from one refit to the next), counted where it is decisive
// (|mean| >= sd) where either of the two fails: a failure on both agrees,
// a failure on one only (a spurious or a missed counterexample) disagrees.
// Where both are safe nothing is counted: with rare failures most of the
// box is safe on any level, and a level that says so there has told
// nothing the search uses. A level whose disagreements outnumber its
// agreements by kCutMargin or more is cut: the scale from it into the next level is fixed at 0 (eta, and the
// linear form's slopes), so the levels above it, the top included, are
// predicted from their own data as if it were absent, and the fit is
// repeated under that constraint. Each refit decides afresh from its data.
// A level whose counterexamples count as the top level's (a prefix level:
// it only misses) is never cut.
#pragma once

#include "model/fit.hpp"

#include <vector>

namespace mfal::model {

// Disagreements minus agreements at which a level is cut.
constexpr int kCutMargin = 2;

struct SignAgreement {
  int agree = 0, disagree = 0;  // decisive held-out predictions at top-level observations where one fails
  bool cut() const { return disagree - agree >= kCutMargin; }
};

// Level `level`'s (below the top) held-out sign agreement with gp's top-level
// observations: the sub-model of levels 0 .. level on their own data, fitted
// with `options` from gp's hyperparameters.
SignAgreement held_out_sign_agreement(const MultiFidelityGp &gp, uint32_t level, const Eigen::VectorXd &box_width,
                                      const FitOptions &options);

// Which scales to fix at 0 (FitOptions::cut_scale): entry l + 1 is set for
// every level l below the top that is not exempt and whose agreement is cut().
std::vector<bool> levels_to_cut(const MultiFidelityGp &gp, const std::vector<bool> &exempt, const Eigen::VectorXd &box_width,
                                const FitOptions &options);

// gp fitted with `options`, then, if levels_to_cut names any, refitted from
// that optimum with those scales fixed at 0. Returns the scales fixed
// (empty: none).
std::vector<bool> fit_cutting_levels(MultiFidelityGp &gp, const Eigen::VectorXd &box_width, FitOptions options,
                                     const std::vector<bool> &exempt);

}  // namespace mfal::model
