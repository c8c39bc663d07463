// The "calibrated" level cut (level_cut.hpp): its Bayes factor against
// closed-form integrals of the same model, invariance under y -> s y, and on
// fitted GPs at output scales 1e-3, 1 and 1e3 a level whose counterexamples
// the top level refutes is cut while a faithful level whose GP is unsure
// near the edges of its small failure regions is kept.
#include "model/level_cut.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mfal::model::test {
namespace {

// A prediction that is sure of its sign (sd 0), or one with mean m and sd s.
HeldOutSign sure(bool level_fails, bool top_fails) { return {level_fails ? -1.0 : 1.0, 0.0, top_fails}; }
HeldOutSign unsure(double mean, double sd, bool top_fails) { return {mean, sd * sd, top_fails}; }

// log M(a = 0) - log M(a ~ U) for k refuted (sure failure, top safe) and c
// confirmed (sure failure, top fails) predictions, integrated by hand:
//   M(a = 0) = int pi^c (1 - pi)^k dpi = B(c + 1, k + 1),
//   M(a ~ U) = int int (1 - a)^k (1 - pi)^k (a + (1 - a) pi)^c da dpi,
// the second expanded binomially: (a + (1 - a) pi)^c = sum_j C(c, j) a^(c - j) ((1 - a) pi)^j.
double closed_form(int k, int c) {
  auto beta = [](double x, double y) { return std::exp(std::lgamma(x) + std::lgamma(y) - std::lgamma(x + y)); };
  double follows = 0.0;
  for (int j = 0; j <= c; ++j) {
    const double binomial = std::exp(std::lgamma(c + 1.0) - std::lgamma(j + 1.0) - std::lgamma(c - j + 1.0));
    follows += binomial * beta(c - j + 1.0, k + j + 1.0) * beta(j + 1.0, k + 1.0);
  }
  return std::log(beta(c + 1.0, k + 1.0)) - std::log(follows);
}

TEST(CalibratedLevelCut, BayesFactorMatchesClosedForms) {
  EXPECT_EQ(log_evidence_against({}), 0.0);  // no data: no verdict
  for (int k = 0; k <= 4; ++k)
    for (int c = 0; c <= 3; ++c) {
      std::vector<HeldOutSign> s;
      for (int i = 0; i < k; ++i) s.push_back(sure(true, false));
      for (int i = 0; i < c; ++i) s.push_back(sure(true, true));
      // The 64-point midpoint grid's error on these polynomials of degree <= 7.
      EXPECT_NEAR(log_evidence_against(s), closed_form(k, c), 2e-3) << k << " refuted, " << c << " confirmed";
    }
  // k refuted alone: M(0) = 1 / (k + 1), M(U) = 1 / (k + 1)^2, so the factor is k + 1.
  EXPECT_NEAR(log_evidence_against({sure(true, false), sure(true, false)}), std::log(3.0), 1e-3);
  // A prediction at even odds tells nothing, whatever the top level did.
  EXPECT_NEAR(log_evidence_against({unsure(0.0, 1.0, false)}), 0.0, 1e-12);
  EXPECT_NEAR(log_evidence_against({unsure(0.0, 1.0, true)}), 0.0, 1e-12);
}

// An unsure wrong prediction weighs less than a sure one, and the factor
// depends on mean / sd only.
TEST(CalibratedLevelCut, WeighsAPredictionByItsOwnSd) {
  const std::vector<HeldOutSign> sure_wrong = {sure(true, false), sure(false, false)};
  const std::vector<HeldOutSign> unsure_wrong = {unsure(-0.3, 1.0, false), sure(false, false)};
  EXPECT_GT(log_evidence_against(sure_wrong), log_evidence_against(unsure_wrong) + 0.1);
  for (double scale : {1e-3, 1e3}) {
    const std::vector<HeldOutSign> scaled = {unsure(-0.3 * scale, scale, false), {scale, 0.0, false}};
    EXPECT_NEAR(log_evidence_against(scaled), log_evidence_against(unsure_wrong), 1e-12) << scale;
  }
}

// The threshold, and each refit deciding afresh: two sure refuted
// counterexamples and a safe run are not enough (factor 2.77), three are
// (3.8); a level cut so is taken back once the top level confirms its
// failures and its safe predictions.
TEST(CalibratedLevelCut, CutOnSubstantialEvidenceAndTakenBackWhenItTurns) {
  std::vector<HeldOutSign> s = {sure(true, false), sure(true, false), sure(false, false)};
  EXPECT_FALSE(cuts(LevelCut::calibrated, s));
  s.push_back(sure(true, false));
  EXPECT_TRUE(cuts(LevelCut::calibrated, s));
  for (int i = 0; i < 3; ++i) s.push_back(sure(true, true));
  for (int i = 0; i < 3; ++i) s.push_back(sure(false, false));
  EXPECT_FALSE(cuts(LevelCut::calibrated, s));
}

// Cheap observations g(x_i) at `cheap` points and top-level runs of top(x),
// both times `scale`.
struct TwoLevelData {
  RowMatrix x;
  std::vector<uint32_t> levels;
  Eigen::VectorXd y;
  TwoLevelData(const std::vector<double> &cheap, double (*g)(double), const std::vector<double> &top, double (*t)(double),
               double scale) {
    const long n = static_cast<long>(cheap.size() + top.size());
    x.resize(n, 1);
    y.resize(n);
    for (long i = 0; i < n; ++i) {
      const bool at_top = i >= static_cast<long>(cheap.size());
      x(i, 0) = at_top ? top[static_cast<size_t>(i) - cheap.size()] : cheap[static_cast<size_t>(i)];
      levels.push_back(at_top ? 1 : 0);
      y[i] = scale * (at_top ? t(x(i, 0)) : g(x(i, 0)));
    }
  }
  MultiFidelityGp fitted() const {
    MultiFidelityGp gp(1, 2);
    gp.set_data(x, levels, y);
    FitOptions o;
    o.seed = 11;
    fit_hyperparameters(gp, Eigen::VectorXd::Ones(1), o);
    return gp;
  }
};

// Two small failure regions, around 1/4 and 3/4 (g < 0 where cos(4 pi x) < -0.8).
double two_regions(double x) { return std::cos(4.0 * M_PI * x) + 0.8; }
// A level failing where g does and also on (0.4, 0.6), where the top is safe.
double spurious_middle(double x) { return x > 0.4 && x < 0.6 ? -0.5 : two_regions(x); }

std::vector<double> grid(int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back((i + 0.5) / n);
  return v;
}

TEST(CalibratedLevelCut, LyingLevelIsCut) {
  for (double scale : {1e-3, 1.0, 1e3}) {
    // Top-level runs at three of the lying level's failures (refuted) and one safe point.
    const TwoLevelData d(grid(20), spurious_middle, {0.425, 0.475, 0.525, 0.925}, two_regions, scale);
    const MultiFidelityGp gp = d.fitted();
    FitOptions o;
    o.seed = 11;
    EXPECT_GT(log_evidence_against(held_out_signs(gp, 0, Eigen::VectorXd::Ones(1), o)), 0.0) << scale;
    EXPECT_EQ(levels_to_cut(gp, {}, Eigen::VectorXd::Ones(1), o, LevelCut::calibrated),
              (std::vector<bool>{false, true}))
        << scale;
  }
}

TEST(CalibratedLevelCut, FaithfulLevelUnsureNearItsRegionsEdgesIsKept) {
  for (double scale : {1e-3, 1.0, 1e3}) {
    // The cheap level is the top level (faithful), seen at 6 points only, so
    // its GP is unsure near the regions' edges, where the top-level runs went
    // and where it predicts the wrong sign.
    const std::vector<double> top = {0.19, 0.2, 0.25, 0.3, 0.31, 0.7, 0.75, 0.8, 0.5};
    const TwoLevelData d(grid(6), two_regions, top, two_regions, scale);
    const MultiFidelityGp gp = d.fitted();
    FitOptions o;
    o.seed = 11;
    const std::vector<HeldOutSign> signs = held_out_signs(gp, 0, Eigen::VectorXd::Ones(1), o);
    ASSERT_EQ(signs.size(), top.size());
    int wrong = 0;  // the premise: predictions of the wrong sign at the edges (0.2, 0.3, 0.7, 0.8 fail)
    for (const HeldOutSign &h : signs) wrong += (h.mean < 0.0) != h.top_fails;
    EXPECT_GE(wrong, 3) << scale;
    EXPECT_LT(log_evidence_against(signs), 0.0) << scale;
    EXPECT_TRUE(levels_to_cut(gp, {}, Eigen::VectorXd::Ones(1), o, LevelCut::calibrated).empty()) << scale;
  }
}

}  // namespace
}  // namespace mfal::model::test
