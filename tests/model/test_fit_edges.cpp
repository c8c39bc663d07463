// The AR1 fit at the edges of its hyperparameter box: the log marginal
// likelihood against an independent dense reference on a grid that holds
// every corner of the box, with the data at output scales 1e-6 … 1e6.
#include "dense_reference.hpp"
#include "model/fit.hpp"
#include "model/likelihood.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>

namespace mfal::model::test {
namespace {

double forrester_high(double x) { return std::pow(6 * x - 2, 2) * std::sin(12 * x - 4); }
double forrester_low(double x) { return 0.5 * forrester_high(x) + 10 * (x - 0.5) + 5; }

// Twelve low and six high points of the two-level Forrester function.
struct ForresterDesign {
  RowMatrix x{18, 1};
  std::vector<uint32_t> levels;
  std::vector<Point> points;
  Eigen::VectorXd y{18};
  explicit ForresterDesign(double scale) {
    for (int i = 0; i < 18; ++i) {
      const bool high = i >= 12;
      const double xi = high ? 0.1 + 0.16 * (i - 12) : (i + 0.5) / 12.0;
      x(i, 0) = xi;
      levels.push_back(high ? 1 : 0);
      points.push_back({{xi}, levels.back()});
      y[i] = scale * (high ? forrester_high(xi) : forrester_low(xi));
    }
  }
};

// log N(y | 0, K) by an eigendecomposition in long double, and K's condition number.
struct DenseLml {
  long double value;
  double condition;
};
DenseLml dense_lml(const Ar1Hyperparameters &h, const std::vector<Point> &pts, const Eigen::VectorXd &y) {
  using MatrixL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  using VectorL = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
  const size_t n = pts.size();
  MatrixL k(n, n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) k(i, j) = ref_cov(h, pts[i], pts[j]) + (i == j ? h.noise[pts[i].level] : 0.0);
  Eigen::SelfAdjointEigenSolver<MatrixL> eig(k);
  const VectorL lambda = eig.eigenvalues();
  const VectorL z = eig.eigenvectors().transpose() * y.cast<long double>();
  long double quad = 0, logdet = 0;
  for (Eigen::Index i = 0; i < lambda.size(); ++i) {
    quad += z[i] * z[i] / lambda[i];
    logdet += std::log(lambda[i]);
  }
  const long double value = -0.5L * quad - 0.5L * logdet - 0.5L * static_cast<long double>(n) * std::log(2.0L * M_PIl);
  return {value, static_cast<double>(lambda.maxCoeff() / lambda.minCoeff())};
}

// Every packed coordinate at its lower bound, its upper bound and the middle:
// 3^7 points for two levels in one dimension, the 128 corners among them.
TEST(FitEdges, LikelihoodMatchesTheDenseReferenceOnTheWholeBox) {
  const Eigen::VectorXd width = Eigen::VectorXd::Ones(1);
  Eigen::VectorXd lower, upper;
  hyperparameter_bounds(width, 2, FitOptions{}, lower, upper);
  const Eigen::Index p = lower.size();
  ASSERT_EQ(p, 7);
  for (double scale : {1e-6, 1e-3, 1.0, 1e3, 1e6}) {
    const ForresterDesign design(scale);
    MultiFidelityGp gp(1, 2);
    gp.set_data(design.x, design.levels, design.y);
    // The normalised targets the fit sees do not depend on the output unit.
    const ForresterDesign unit(1.0);
    MultiFidelityGp gp_unit(1, 2);
    gp_unit.set_data(unit.x, unit.levels, unit.y);
    ASSERT_LT((gp.normalised_targets() - gp_unit.normalised_targets()).cwiseAbs().maxCoeff(), 1e-12) << scale;

    Ar1Likelihood likelihood(design.x, design.levels, gp.normalised_targets(), KernelType::Rbf, 2);
    double worst = 0.0, worst_condition = 0.0;  // largest error in units of its allowance
    std::vector<double> packed(static_cast<size_t>(p));
    for (int code = 0; code < 2187; ++code) {
      for (Eigen::Index j = 0, c = code; j < p; ++j, c /= 3)
        packed[static_cast<size_t>(j)] = c % 3 == 0 ? lower[j] : c % 3 == 1 ? upper[j] : 0.5 * (lower[j] + upper[j]);
      Ar1Hyperparameters h(KernelType::Rbf, 1, 2);
      h.unpack(packed.data());
      const DenseLml ref = dense_lml(h, design.points, gp.normalised_targets());
      const double value = likelihood.evaluate(packed.data(), nullptr);
      // A Cholesky in double loses about cond(K)·eps of the quadratic form;
      // a jitter (robust_cholesky) would change the value by far more.
      const double allowance =
          16.0 * std::numeric_limits<double>::epsilon() * ref.condition * (1.0 + std::abs(static_cast<double>(ref.value)));
      const double error = std::abs(value - static_cast<double>(ref.value));
      worst = std::max(worst, error / allowance);
      worst_condition = std::max(worst_condition, ref.condition);
      ASSERT_LE(error, allowance) << "scale " << scale << ", grid point " << code << ", cond " << ref.condition;
    }
    std::cout << "scale " << scale << ": 2187 grid points, worst error " << worst << " of its allowance, largest cond(K) "
              << worst_condition << "\n";
  }
}

}  // namespace
}  // namespace mfal::model::test
