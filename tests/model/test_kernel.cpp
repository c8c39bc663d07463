// Kernel values against their closed forms; gradients with respect to the
// inputs and to the log-hyperparameters against central finite differences
// over random hyperparameters.
#include "finite_difference.hpp"
#include "model/ar1_prior.hpp"
#include "model/kernel.hpp"

#include <mfal/cpp/errors.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using mfal::model::Kernel;
using mfal::model::KernelType;
using mfal::model::test::central_difference;

namespace {

Kernel random_kernel(KernelType type, size_t d, std::mt19937_64 &rng) {
  std::uniform_real_distribution<double> u(-1.5, 1.0);
  Kernel k(type, d);
  std::vector<double> p(k.num_params());
  for (double &v : p) v = u(rng);
  k.set_log_params(p.data());
  return k;
}

std::vector<double> random_point(size_t d, std::mt19937_64 &rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x(d);
  for (double &v : x) v = u(rng);
  return x;
}

class KernelTest : public ::testing::TestWithParam<KernelType> {};

TEST_P(KernelTest, ValueMatchesClosedForm) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const size_t d = 1 + trial % 5;
    Kernel k = random_kernel(GetParam(), d, rng);
    auto a = random_point(d, rng), b = random_point(d, rng);
    double r2 = 0.0;
    for (size_t j = 0; j < d; ++j) r2 += std::pow((a[j] - b[j]) / k.lengthscales()[j], 2);
    const double r = std::sqrt(r2);
    const double expected = GetParam() == KernelType::Rbf
                                ? k.variance() * std::exp(-0.5 * r2)
                                : k.variance() * (1 + std::sqrt(5.0) * r + 5.0 * r2 / 3.0) * std::exp(-std::sqrt(5.0) * r);
    EXPECT_NEAR(k.value(a.data(), b.data()), expected, 1e-12 * k.variance());
    EXPECT_NEAR(k.value(a.data(), a.data()), k.variance(), 1e-12 * k.variance());
    EXPECT_DOUBLE_EQ(k.value(a.data(), b.data()), k.value(b.data(), a.data()));
  }
}

TEST_P(KernelTest, InputGradientMatchesFiniteDifferences) {
  std::mt19937_64 rng(2);
  const double h = 1e-6;
  for (int trial = 0; trial < 30; ++trial) {
    const size_t d = 1 + trial % 7;
    Kernel k = random_kernel(GetParam(), d, rng);
    auto a = random_point(d, rng), b = random_point(d, rng);
    std::vector<double> g(d);
    k.grad_a(a.data(), b.data(), g.data());
    for (size_t j = 0; j < d; ++j) {
      const double fd = central_difference([&](const auto &v) { return k.value(v.data(), b.data()); }, a, j, h);
      EXPECT_NEAR(g[j], fd, 1e-6 * (1 + std::abs(fd))) << "trial " << trial << " dim " << j;
    }
  }
}

TEST_P(KernelTest, HyperparameterGradientMatchesFiniteDifferences) {
  std::mt19937_64 rng(3);
  const double h = 1e-6;
  for (int trial = 0; trial < 30; ++trial) {
    const size_t d = 1 + trial % 7;
    Kernel k = random_kernel(GetParam(), d, rng);
    auto a = random_point(d, rng), b = random_point(d, rng);
    std::vector<double> p(k.num_params()), g(k.num_params());
    k.log_params(p.data());
    k.grad_log_params(a.data(), b.data(), g.data());
    for (size_t j = 0; j < p.size(); ++j) {
      const double fd = central_difference(
          [&](const auto &v) {
            Kernel kv = k;
            kv.set_log_params(v.data());
            return kv.value(a.data(), b.data());
          },
          p, j, h);
      EXPECT_NEAR(g[j], fd, 1e-6 * (1 + std::abs(fd))) << "trial " << trial << " param " << j;
    }
  }
}

TEST_P(KernelTest, GradientAtCoincidentPointsIsZero) {
  Kernel k(GetParam(), 3);
  std::vector<double> a{0.1, -0.2, 0.3}, g(3);
  k.grad_a(a.data(), a.data(), g.data());
  for (double v : g) EXPECT_EQ(v, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Kernels, KernelTest, ::testing::Values(KernelType::Rbf, KernelType::Matern52),
                         [](const auto &p) { return std::string(mfal::model::kernel_name(p.param)); });

TEST(KernelParse, RejectsUnknownNames) {
  EXPECT_EQ(mfal::model::parse_kernel_type("rbf"), KernelType::Rbf);
  EXPECT_EQ(mfal::model::parse_kernel_type("matern52"), KernelType::Matern52);
  EXPECT_THROW(mfal::model::parse_kernel_type("linear"), mfal::sdk::InvalidArgument);
}

// core/model throws one family (sdk::Error): callers catch it, and the host
// model API's guard maps it to a status code.
TEST(KernelParse, BadArgumentsThrowTheModelFamily) {
  Kernel k(KernelType::Rbf, 2);
  EXPECT_THROW(k.set_variance(-1.0), mfal::sdk::InvalidArgument);
  EXPECT_THROW(k.set_lengthscales(Eigen::VectorXd::Ones(3)), mfal::sdk::InvalidArgument);
  EXPECT_THROW(Kernel(KernelType::Rbf, 0), mfal::sdk::InvalidArgument);
  EXPECT_THROW(mfal::model::Ar1Hyperparameters(KernelType::Rbf, 2, 0), mfal::sdk::InvalidArgument);
}

}  // namespace
