// Cutting a lower level by held-out sign agreement (level_cut.hpp): the
// count against a hand count on points where the cheap level was observed
// (its held-out prediction there is its own observation), the cut after
// kCutMargin more disagreements than agreements and not before, the scale
// fixed at exactly 0 (no covariance between the levels anywhere), a faithful
// level and an exempt (prefix) level never cut; at output scales 1e-3, 1, 1e3.
#include "model/level_cut.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mfal::model::test {
namespace {

// A cheap level failing on [0, 1/2) (x - 1/2) at 10 points (i + 0.5) / 10,
// and top-level runs at some of those points with the given robustness.
struct CutDesign {
  RowMatrix x;
  std::vector<uint32_t> levels;
  Eigen::VectorXd y;
  CutDesign(const std::vector<std::pair<double, double>> &top, double scale) {
    const long n = 10 + static_cast<long>(top.size());
    x.resize(n, 1);
    y.resize(n);
    for (long i = 0; i < 10; ++i) {
      x(i, 0) = (i + 0.5) / 10.0;
      levels.push_back(0);
      y[i] = scale * (x(i, 0) - 0.5);
    }
    for (size_t t = 0; t < top.size(); ++t) {
      x(10 + static_cast<long>(t), 0) = top[t].first;
      levels.push_back(1);
      y[10 + static_cast<long>(t)] = scale * top[t].second;
    }
  }
  MultiFidelityGp gp() const {
    MultiFidelityGp g(1, 2);
    g.set_data(x, levels, y);
    return g;
  }
};

const Eigen::VectorXd kWidth = Eigen::VectorXd::Ones(1);

FitOptions options() {
  FitOptions o;
  o.seed = 7;
  return o;
}

double cross_covariance_at(const MultiFidelityGp &gp, double x) {
  const double xs[2] = {x, x};
  const uint32_t lv[2] = {0, 1};
  double mean[2], cov[4];
  gp.joint(xs, lv, 2, mean, cov);
  return cov[1];
}

TEST(LevelCut, HeldOutAgreementMatchesAHandCount) {
  for (double scale : {1e-3, 1.0, 1e3}) {
    // 0.05, 0.15: both fail (agree); 0.35: the cheap level fails, the top
    // does not (spurious); 0.75: the top fails, the cheap level does not
    // (missed); 0.85, 0.95: both safe (not counted).
    const CutDesign d({{0.05, -0.3}, {0.15, -0.2}, {0.35, 0.4}, {0.75, -0.1}, {0.85, 0.2}, {0.95, 0.3}}, scale);
    MultiFidelityGp gp = d.gp();
    fit_hyperparameters(gp, kWidth, options());
    const SignAgreement s = held_out_sign_agreement(gp, 0, kWidth, options());
    EXPECT_EQ(s.agree, 2) << scale;
    EXPECT_EQ(s.disagree, 2) << scale;
    EXPECT_FALSE(s.cut()) << scale;
  }
}

TEST(LevelCut, CutAfterTwoMoreDisagreementsThanAgreementsAndNotBefore) {
  for (double scale : {1e-3, 1.0, 1e3}) {
    // One refuted cheap counterexample: kept, the scale fitted freely.
    MultiFidelityGp one = CutDesign({{0.25, 0.3}, {0.85, 0.2}}, scale).gp();
    EXPECT_TRUE(fit_cutting_levels(one, kWidth, options(), {}, LevelCut::sign).empty()) << scale;
    EXPECT_NE(one.hyperparameters().eta[1], 0.0) << scale;
    EXPECT_NE(cross_covariance_at(one, 0.5), 0.0) << scale;
    // Two: cut. The scale is exactly 0, so no covariance is left anywhere.
    MultiFidelityGp two = CutDesign({{0.25, 0.3}, {0.35, 0.4}, {0.85, 0.2}}, scale).gp();
    const std::vector<bool> cut = fit_cutting_levels(two, kWidth, options(), {}, LevelCut::sign);
    ASSERT_EQ(cut, (std::vector<bool>{false, true})) << scale;
    EXPECT_EQ(two.hyperparameters().eta[1], 0.0) << scale;
    for (double x : {0.0, 0.3, 0.5, 0.77, 1.0}) EXPECT_EQ(cross_covariance_at(two, x), 0.0) << scale << " " << x;
    // A confirmed one on top of the two refuted ones: 2 - 1 < 2, kept.
    MultiFidelityGp mixed = CutDesign({{0.05, -0.2}, {0.25, 0.3}, {0.35, 0.4}}, scale).gp();
    EXPECT_TRUE(fit_cutting_levels(mixed, kWidth, options(), {}, LevelCut::sign).empty()) << scale;
    // An exempt level (a prefix: its counterexamples count) is never cut.
    MultiFidelityGp exempt = CutDesign({{0.15, 0.3}, {0.25, 0.3}, {0.35, 0.4}}, scale).gp();
    EXPECT_TRUE(fit_cutting_levels(exempt, kWidth, options(), {true}, LevelCut::sign).empty()) << scale;
    EXPECT_NE(exempt.hyperparameters().eta[1], 0.0) << scale;
  }
}

TEST(LevelCut, FaithfulLevelIsNotCut) {
  for (double scale : {1e-3, 1.0, 1e3}) {
    MultiFidelityGp gp = CutDesign({{0.05, -0.45}, {0.25, -0.25}, {0.45, -0.05}, {0.65, 0.15}}, scale).gp();
    EXPECT_TRUE(fit_cutting_levels(gp, kWidth, options(), {}, LevelCut::sign).empty()) << scale;
    const SignAgreement s = held_out_sign_agreement(gp, 0, kWidth, options());
    EXPECT_EQ(s.agree, 3) << scale;
    EXPECT_EQ(s.disagree, 0) << scale;
  }
}

// The cut fit's optimum respects the constraint from any start: a refit
// from hyperparameters with eta 2 still ends at 0.
TEST(LevelCut, FixedScaleHoldsThroughTheFit) {
  MultiFidelityGp gp = CutDesign({{0.25, 0.3}, {0.35, 0.4}}, 1.0).gp();
  Ar1Hyperparameters h = gp.hyperparameters();
  h.eta[1] = 2.0;
  gp.set_hyperparameters(h);
  FitOptions o = options();
  o.cut_scale = {false, true};
  fit_hyperparameters(gp, kWidth, o);
  EXPECT_EQ(gp.hyperparameters().eta[1], 0.0);
}

}  // namespace
}  // namespace mfal::model::test
