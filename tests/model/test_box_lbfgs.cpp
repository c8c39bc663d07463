// The fit's optimiser steps back from trial points that cannot be evaluated
// (a failed Cholesky) instead of ending the start there, at objective scales
// from 1e-6 to 1e6.
#include "model/box_lbfgs.hpp"

#include <mfal/cpp/errors.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>

namespace mfal::model {
namespace {

// -scale·Σ log cosh(x_k - 1) on [-10, 10]², which cannot be evaluated where
// x_0 + x_1 > 3. The optimum (1, 1) is inside the evaluable part; from
// (-8, -8) the curvature is nearly zero, so a quasi-Newton step from there
// overshoots the optimum into the failing part, at any scale.
struct WalledValley {
  double scale;
  unsigned failures = 0;
  double operator()(const double *x, double *grad) {
    if (x[0] + x[1] > 3.0) {
      ++failures;
      throw sdk::NumericalError("covariance matrix is not positive definite");
    }
    if (grad)
      for (int k = 0; k < 2; ++k) grad[k] = -scale * std::tanh(x[k] - 1.0);
    return -scale * (std::log(std::cosh(x[0] - 1.0)) + std::log(std::cosh(x[1] - 1.0)));
  }
};

class BoxLbfgsScale : public ::testing::TestWithParam<double> {};

TEST_P(BoxLbfgsScale, StepsBackFromAFailedEvaluationAndConverges) {
  const double scale = GetParam();
  const Eigen::Vector2d lower(-10.0, -10.0), upper(10.0, 10.0);
  WalledValley bowl{scale};
  Eigen::VectorXd x = Eigen::Vector2d(-8.0, -8.0);
  BoxLbfgsSettings settings;
  settings.relative_tolerance = 1e-12;
  const BoxLbfgsOutcome out = maximise_in_box(std::ref(bowl), x, lower, upper, settings);
  ASSERT_TRUE(out.found);
  EXPECT_GE(bowl.failures, 1u) << "the wall was never hit: the test does not exercise the step-back";
  EXPECT_GE(out.backtracks, 1u);
  EXPECT_FALSE(out.hit_limit);
  // NLopt's L-BFGS also stops on an absolute gradient threshold, which a
  // small objective scale reaches early (x accurate to ~1e-8 / scale).
  const double accuracy = std::max(1e-5, 1e-8 / scale);
  std::cout << "scale " << scale << ": " << bowl.failures << " failed evaluations, " << out.backtracks << " step-backs, "
            << out.evaluations << " evaluations, ends at (" << x[0] << ", " << x[1] << ")\n";
  EXPECT_NEAR(x[0], 1.0, accuracy);
  EXPECT_NEAR(x[1], 1.0, accuracy);
}

INSTANTIATE_TEST_SUITE_P(Scales, BoxLbfgsScale, ::testing::Values(1e-6, 1e-3, 1.0, 1e3, 1e6));

TEST(BoxLbfgs, AStartThatCannotBeEvaluatedFindsNothing) {
  const Eigen::Vector2d lower(-10.0, -10.0), upper(10.0, 10.0);
  WalledValley bowl{1.0};
  Eigen::VectorXd x = Eigen::Vector2d(5.0, 5.0);
  const BoxLbfgsOutcome out = maximise_in_box(std::ref(bowl), x, lower, upper, {});
  EXPECT_FALSE(out.found);
  EXPECT_EQ(out.evaluations, 1u);
  EXPECT_EQ(x, Eigen::VectorXd(Eigen::Vector2d(5.0, 5.0)));
}

TEST(BoxLbfgs, OtherErrorsPropagate) {
  const Eigen::VectorXd lower = Eigen::VectorXd::Zero(1), upper = Eigen::VectorXd::Ones(1);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 0.5);
  const BoxObjective broken = [](const double *, double *) -> double { throw std::runtime_error("plugin bug"); };
  EXPECT_THROW(maximise_in_box(broken, x, lower, upper, {}), std::runtime_error);
}

}  // namespace
}  // namespace mfal::model
