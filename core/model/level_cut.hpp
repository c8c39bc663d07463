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
// agreements by kCutMargin or more is cut ("sign").
//
// "calibrated" weighs the same held-out predictions by their own
// uncertainty instead of counting the decisive ones: near the edge of a
// small failure region a faithful level's GP, interpolating its data,
// predicts the wrong sign about as often as its sd says, and the count cut
// such levels. With q_i = P(f_l(x_i) < 0) from the held-out predictive,
// the top level's outcome at x_i is modelled as
//
//   P(top fails at x_i) = a q_i + (1 - a) pi,
//
// the top following the level's sign with probability a and otherwise
// failing at its own base rate pi (a level that says nothing about the
// top's sign: a = 0). a and pi have uniform priors; the posterior is
// integrated on a grid. Every top-level observation counts, the both-safe
// ones included: where the top fails often, a level that tells where it
// does not has told something, and where it rarely fails the base rate
// explains safe outcomes as well and they weigh little. A prediction at
// even odds (q = 1/2) weighs nothing. The level is cut when the Bayes
// factor of a = 0 against a uniform a exceeds kEvidenceToCut: k sure
// predictions the top refuted and nothing else give k + 1, so it takes
// three such (about what "sign" needs), an unsure one counts for less and
// a confirmed one takes some back. A factor of 1 (cut as soon as a = 0 is
// the likelier) took the misleading rows further but cost the faithful
// ones 8-24 % (docs/benchmarks-multifidelity.md).
//
// A cut level's scale from it into the next level is fixed at 0 (eta, and
// the linear form's slopes), so the levels above it, the top included, are
// predicted from their own data as if it were absent, and the fit is
// repeated under that constraint. Each refit decides afresh from its data,
// so a level the data turn back to is taken back.
// A level whose counterexamples count as the top level's (a prefix level:
// it only misses) is never cut.
#pragma once

#include "model/fit.hpp"
#include "model/level_scale.hpp"

#include <vector>

namespace mfal::model {

// Disagreements minus agreements at which "sign" cuts a level.
constexpr int kCutMargin = 2;
// The Bayes factor at which "calibrated" cuts a level (Jeffreys' "substantial").
constexpr double kEvidenceToCut = 3.0;

struct SignAgreement {
  int agree = 0, disagree = 0;  // decisive held-out predictions at top-level observations where one fails
  bool cut() const { return disagree - agree >= kCutMargin; }
};

// A level's held-out predictive at one top-level observation, and whether
// the top level failed there.
struct HeldOutSign {
  double mean = 0.0, var = 0.0;
  bool top_fails = false;
};

// Level `level`'s (below the top) held-out predictions at gp's top-level
// observations: the sub-model of levels 0 .. level on their own data, fitted
// with `options` from gp's hyperparameters. Empty when either side has no data.
std::vector<HeldOutSign> held_out_signs(const MultiFidelityGp &gp, uint32_t level, const Eigen::VectorXd &box_width,
                                        const FitOptions &options);

// The "sign" count of those predictions.
SignAgreement sign_agreement(const std::vector<HeldOutSign> &signs);
SignAgreement held_out_sign_agreement(const MultiFidelityGp &gp, uint32_t level, const Eigen::VectorXd &box_width,
                                      const FitOptions &options);

// The "calibrated" rule's log Bayes factor of a = 0 (the level tells
// nothing of the top level's sign) against a uniform a (0 without data),
// the integrals on a 64 x 64 midpoint grid.
double log_evidence_against(const std::vector<HeldOutSign> &signs);

// Whether `rule` cuts a level with these held-out predictions.
bool cuts(LevelCut rule, const std::vector<HeldOutSign> &signs);

// Which scales to fix at 0 (FitOptions::cut_scale): entry l + 1 is set for
// every level l below the top that is not exempt and that `rule` cuts
// (LevelCut::none: none, and no held-out fit).
std::vector<bool> levels_to_cut(const MultiFidelityGp &gp, const std::vector<bool> &exempt, const Eigen::VectorXd &box_width,
                                const FitOptions &options, LevelCut rule);

// gp fitted with `options`, then, if levels_to_cut names any, refitted from
// that optimum with those scales fixed at 0. Returns the scales fixed
// (empty: none).
std::vector<bool> fit_cutting_levels(MultiFidelityGp &gp, const Eigen::VectorXd &box_width, FitOptions options,
                                     const std::vector<bool> &exempt, LevelCut rule);

}  // namespace mfal::model
