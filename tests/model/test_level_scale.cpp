// The linear level scale (level_scale.hpp) where a cheap level is faithful
// in one half of the box and wrong in the other: the top level is the cheap
// one on [0, 1/2] and the cheap one times 1 - 4 (x - 1/2) on [1/2, 1] (of
// opposite sign past 3/4). AR1's one factor must average the two halves;
// the linear scale predicts the top level better, at every output scale.
// (Its posterior against the dense reference and its likelihood's gradient
// are in test_gp.cpp and test_likelihood.cpp.) Level scale "auto"
// (level_scale_choice.hpp) keeps the linear form there and the constant
// one on data a constant-scale AR1 made.
#include "model/fit.hpp"
#include "model/level_scale_choice.hpp"
#include "model/likelihood.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace mfal::model::test {
namespace {

double half_faithful_cheap(double x) { return std::pow(6 * x - 2, 2) * std::sin(12 * x - 4); }
double half_faithful_top(double x) { return (x < 0.5 ? 1.0 : 1.0 - 4.0 * (x - 0.5)) * half_faithful_cheap(x); }

// A top level that is the cheap one under a constant scale: Forrester's
// high level, 2 f_low - 20 (x - 1/2) + 10 (eta = 2, a linear gap).
double constant_scale_top(double x) { return 2.0 * half_faithful_cheap(x) - 20.0 * (x - 0.5) + 10.0; }

// Sixteen cheap points and seven top-level points, at output scale `scale`.
struct HalfFaithfulDesign {
  RowMatrix x{23, 1};
  std::vector<uint32_t> levels;
  Eigen::VectorXd y{23};
  explicit HalfFaithfulDesign(double scale, double (*top_level)(double) = half_faithful_top) {
    for (int i = 0; i < 23; ++i) {
      const bool top = i >= 16;
      const double xi = top ? 0.05 + 0.15 * (i - 16) : (i + 0.5) / 16.0;
      x(i, 0) = xi;
      levels.push_back(top ? 1 : 0);
      y[i] = scale * (top ? top_level(xi) : half_faithful_cheap(xi));
    }
  }
};

double top_level_rmse(LevelScale kind, double scale, Ar1Hyperparameters *fitted = nullptr) {
  const HalfFaithfulDesign design(scale);
  MultiFidelityGp gp(1, 2, KernelType::Rbf, {kind, {0.5}, {1.0}});
  gp.set_data(design.x, design.levels, design.y);
  fit_hyperparameters(gp, Eigen::VectorXd::Ones(1));
  if (fitted) *fitted = gp.hyperparameters();
  double sse = 0.0;
  for (int i = 0; i <= 200; ++i) {
    const double x = i / 200.0;
    double mean, var;
    gp.predict(&x, 1, mean, var, nullptr, nullptr);
    sse += std::pow(mean / scale - half_faithful_top(x), 2);
  }
  return std::sqrt(sse / 201.0);
}

TEST(LevelScale, LinearScaleBeatsAr1WhereTheCheapLevelIsFaithfulInOneHalf) {
  for (double scale : {1e-3, 1.0, 1e3}) {
    Ar1Hyperparameters constant(KernelType::Rbf, 1, 2), linear(KernelType::Rbf, 1, 2);
    const double ar1 = top_level_rmse(LevelScale::constant, scale, &constant);
    const double lin = top_level_rmse(LevelScale::linear, scale, &linear);
    std::cout << "scale " << scale << ": top-level RMSE AR1 " << ar1 << " (eta " << constant.eta[1] << "), linear " << lin
              << " (eta " << linear.eta[1] << ", slope " << linear.slope[1] << ")\n";
    EXPECT_LT(lin, 0.6 * ar1) << "scale " << scale;  // measured 0.64 against 1.22
    // The fitted scale says where the cheap level can be trusted: about 1
    // on the faithful half, below 0 at the right end.
    const double left = linear.eta[1] + linear.slope[1] * (0.1 - 0.5), right = linear.eta[1] + linear.slope[1] * 0.5;
    EXPECT_GT(left, 0.6) << "scale " << scale;
    EXPECT_LT(right, 0.0) << "scale " << scale;
  }
}

// With every slope at 0 the linear form is AR1: the same likelihood and
// posterior (to rounding: the two forms sum the same terms by different code).
TEST(LevelScale, ZeroSlopesAreAr1) {
  const HalfFaithfulDesign design(1.0);
  MultiFidelityGp constant(1, 2), linear(1, 2, KernelType::Rbf, {LevelScale::linear, {0.5}, {1.0}});
  Ar1Hyperparameters hc(KernelType::Rbf, 1, 2), hl(KernelType::Rbf, 1, 2, {LevelScale::linear, {0.5}, {1.0}});
  hc.eta[1] = hl.eta[1] = 0.8;
  hc.kernels[1].set_variance(0.4);
  hl.kernels[1].set_variance(0.4);
  constant.set_hyperparameters(hc);
  linear.set_hyperparameters(hl);
  constant.set_data(design.x, design.levels, design.y);
  linear.set_data(design.x, design.levels, design.y);
  EXPECT_NEAR(linear.normalised_log_marginal_likelihood(), constant.normalised_log_marginal_likelihood(), 1e-9);
  for (double x : {0.0, 0.3, 0.77, 1.0})
    for (uint32_t level : {0u, 1u}) {
      double mc, vc, ml, vl, gmc, gvc, gml, gvl;
      constant.predict(&x, level, mc, vc, &gmc, &gvc);
      linear.predict(&x, level, ml, vl, &gml, &gvl);
      EXPECT_NEAR(ml, mc, 1e-9 * (1 + std::abs(mc)));
      EXPECT_NEAR(vl, vc, 1e-9 * (1 + vc));
      EXPECT_NEAR(gml, gmc, 1e-7 * (1 + std::abs(gmc)));
      EXPECT_NEAR(gvl, gvc, 1e-7 * (1 + std::abs(gvc)));
    }
  // A form that does not match the model's is refused.
  EXPECT_THROW(constant.set_hyperparameters(hl), sdk::InvalidArgument);
}

// The fit as campaigns run it (campaign/model_step.cpp): polished, so the
// verdict is the optimum's and not the search path's.
FitOptions campaign_fit() {
  FitOptions o;
  o.polish_evaluations = FitOptions::kCampaignPolishEvaluations;
  return o;
}

// "auto" on the design above: the model it returns, and the verdict.
LevelScale automatic_choice(double scale, double (*top_level)(double), LevelScaleChoice &choice) {
  const HalfFaithfulDesign design(scale, top_level);
  MultiFidelityGp gp(1, 2);
  gp.set_data(design.x, design.levels, design.y);
  const MultiFidelityGp kept =
      fit_either_level_scale(gp, {LevelScale::linear, {0.5}, {1.0}}, Eigen::VectorXd::Ones(1), campaign_fit(), &choice);
  EXPECT_EQ(kept.level_scale().kind, choice.chosen);
  EXPECT_EQ(kept.num_observations(), 23u);
  // The verdict is the BIC's: ½ k ln n with k = 1 slope, n = 23.
  EXPECT_NEAR(choice.margin, 0.5 * std::log(23.0), 1e-12);
  EXPECT_EQ(choice.chosen == LevelScale::linear,
            choice.log_likelihood_linear - choice.log_likelihood_constant > choice.margin);
  return choice.chosen;
}

// Where the cheap level is faithful in one half and wrong in the other the
// linear form gains far more than its one parameter's ½ ln n; on AR1 data
// it gains less. Each half of the test fails if the choice is forced.
TEST(LevelScale, AutoKeepsTheLinearFormOnlyWhereTheDataCallForIt) {
  for (double scale : {1e-3, 1.0, 1e3}) {
    LevelScaleChoice half, ar1;
    EXPECT_EQ(automatic_choice(scale, half_faithful_top, half), LevelScale::linear) << "scale " << scale;
    EXPECT_EQ(automatic_choice(scale, constant_scale_top, ar1), LevelScale::constant) << "scale " << scale;
    std::cout << "scale " << scale << ": linear gains " << half.log_likelihood_linear - half.log_likelihood_constant
              << " nats on the half-faithful data, " << ar1.log_likelihood_linear - ar1.log_likelihood_constant
              << " on AR1 data (margin " << half.margin << "; " << ar1.log_likelihood_constant << " / "
              << ar1.log_likelihood_linear << ")\n";
  }
}

TEST(LevelScale, AutoMarginIsHalfTheExtraParametersTimesLogN) {
  EXPECT_NEAR(linear_scale_margin(3, 3, 50), 3.0 * std::log(50.0), 1e-12);  // k = 2 levels x 3 slopes
  EXPECT_EQ(linear_scale_margin(4, 1, 50), 0.0);
  // One level has nothing to choose; a tie stays constant.
  EXPECT_EQ(choose_level_scale(0.0, 5.0, 2, 1, 10).chosen, LevelScale::constant);
  const double m = linear_scale_margin(2, 2, 10);
  EXPECT_EQ(choose_level_scale(1.0, 1.0 + m, 2, 2, 10).chosen, LevelScale::constant);
  EXPECT_EQ(choose_level_scale(1.0, 1.0 + m + 1e-9, 2, 2, 10).chosen, LevelScale::linear);
}

}  // namespace
}  // namespace mfal::model::test
