// The batched predictions of ABI 1.2 (predict_batch, cross_covariance_batch)
// through the host model table, against the single-point calls they
// replace, on a two-level GP (RBF and Matérn 5/2) whose data are scaled
// from 1e-6 to 1e6 (the GP normalises, so every scale must agree to the
// same relative accuracy).
#include "model/model_api.hpp"
#include "model/multifidelity_gp.hpp"

#include <mfal/cpp/model_view.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>
#include <vector>

namespace mfal::model {
namespace {

constexpr size_t kDim = 3;

std::shared_ptr<MultiFidelityGp> scaled_gp(double scale, KernelType kernel = KernelType::Rbf) {
  auto gp = std::make_shared<MultiFidelityGp>(kDim, 2, kernel);
  Ar1Hyperparameters h(kernel, kDim, 2);
  h.eta[1] = 0.8;
  h.noise = {1e-4, 1e-6};
  h.kernels[0].set_lengthscales(Eigen::VectorXd::Constant(kDim, 0.4));
  h.kernels[1].set_variance(0.05);
  gp->set_hyperparameters(h);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 40;
  RowMatrix x(n, kDim);
  std::vector<uint32_t> levels;
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    for (size_t j = 0; j < kDim; ++j) x(i, j) = u(rng);
    levels.push_back(i % 4 == 0 ? 1u : 0u);
    y[i] = scale * (std::sin(5 * x(i, 0)) + x(i, 1) * x(i, 2) + 0.3 * levels.back());
  }
  gp->set_data(x, levels, y);
  return gp;
}

// Points at both levels, including two observed inputs (variance near the noise).
std::vector<double> query_points(const MultiFidelityGp &gp, std::vector<uint32_t> &levels) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.2, 1.2);  // a little outside the data too
  std::vector<double> xs;
  for (int i = 0; i < 25; ++i) {
    for (size_t j = 0; j < kDim; ++j) xs.push_back(u(rng));
    levels.push_back(i % 3 == 0 ? 0u : 1u);
  }
  for (int i : {0, 4}) {
    for (size_t j = 0; j < kDim; ++j) xs.push_back(gp.inputs()(i, j));
    levels.push_back(gp.levels()[i]);
  }
  return xs;
}

class BatchPredictions : public ::testing::TestWithParam<std::tuple<double, KernelType>> {};

TEST_P(BatchPredictions, EqualTheSinglePointCallsAtEveryScale) {
  const double scale = std::get<0>(GetParam());
  const auto gp = scaled_gp(scale, std::get<1>(GetParam()));
  const HostModel host(gp, {1.0, 4.0}, std::vector<double>(kDim, 0.0), std::vector<double>(kDim, 1.0));
  const mfal_model_api *api = host.api();
  ASSERT_GE(api->struct_size, MFAL_STRUCT_SIZE(mfal_model_api, cross_covariance_batch));
  std::vector<uint32_t> levels;
  const std::vector<double> xs = query_points(*gp, levels);
  const size_t n = levels.size();

  std::vector<double> mean(n), var(n);
  ASSERT_EQ(api->predict_batch(api->model, xs.data(), levels.data(), n, mean.data(), var.data()), MFAL_OK);
  const double var_scale = scale * scale;
  for (size_t i = 0; i < n; ++i) {
    double m1, v1;
    ASSERT_EQ(api->predict(api->model, &xs[i * kDim], levels[i], &m1, &v1, nullptr, nullptr), MFAL_OK);
    EXPECT_NEAR(mean[i], m1, 1e-12 * scale) << i;
    EXPECT_NEAR(var[i], v1, 1e-12 * var_scale) << i;
  }

  // Cross-covariance of every query point with the first 7 of them.
  const size_t r = 7;
  std::vector<double> cov(n * r);
  ASSERT_EQ(api->cross_covariance_batch(api->model, xs.data(), levels.data(), n, xs.data(), levels.data(), r,
                                        cov.data()),
            MFAL_OK);
  std::vector<double> row(r);
  for (size_t i = 0; i < n; ++i) {
    ASSERT_EQ(api->cross_covariance(api->model, &xs[i * kDim], levels[i], xs.data(), levels.data(), r, row.data(),
                                    nullptr),
              MFAL_OK);
    for (size_t b = 0; b < r; ++b) EXPECT_NEAR(cov[i * r + b], row[b], 1e-12 * var_scale) << i << "," << b;
  }
  // Its diagonal block is the batch's own variance.
  for (size_t b = 0; b < r; ++b) EXPECT_NEAR(cov[b * r + b], var[b], 1e-12 * var_scale) << b;
}

INSTANTIATE_TEST_SUITE_P(ScalesAndKernels, BatchPredictions,
                         ::testing::Combine(::testing::Values(1e-6, 1.0, 1e6),
                                            ::testing::Values(KernelType::Rbf, KernelType::Matern52)));

TEST(BatchPredictionsApi, RejectsBadArgumentsAndAcceptsAnEmptyBatch) {
  const auto gp = scaled_gp(1.0);
  const HostModel host(gp, {1.0, 4.0}, std::vector<double>(kDim, 0.0), std::vector<double>(kDim, 1.0));
  const mfal_model_api *api = host.api();
  double x[kDim] = {0.5, 0.5, 0.5}, mean, var;
  uint32_t bad_level = 2;
  EXPECT_EQ(api->predict_batch(api->model, x, &bad_level, 1, &mean, &var), MFAL_ERR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(api->last_error(api->model)).find("level"), std::string::npos);
  EXPECT_EQ(api->predict_batch(api->model, x, nullptr, 1, &mean, &var), MFAL_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(api->predict_batch(api->model, nullptr, nullptr, 0, nullptr, nullptr), MFAL_OK);
  EXPECT_EQ(api->cross_covariance_batch(api->model, nullptr, nullptr, 0, x, &bad_level, 1, nullptr), MFAL_OK);
}

// The SDK view falls back to single calls on a 1.0 host (table cut short).
TEST(BatchPredictionsApi, ViewFallsBackOnAnOlderHost) {
  const auto gp = scaled_gp(1.0);
  const HostModel host(gp, {1.0, 4.0}, std::vector<double>(kDim, 0.0), std::vector<double>(kDim, 1.0));
  mfal_model_api old = *host.api();
  old.struct_size = MFAL_STRUCT_SIZE(mfal_model_api, last_error);
  old.predict_batch = nullptr;  // must not be read
  old.cross_covariance_batch = nullptr;
  const sdk::ModelView view(&old), full(host.api());
  EXPECT_FALSE(view.has_batch());
  EXPECT_TRUE(full.has_batch());
  std::vector<uint32_t> levels;
  const std::vector<double> xs = query_points(*gp, levels);
  const size_t n = levels.size();
  std::vector<double> m_old(n), v_old(n), m_new(n), v_new(n);
  view.predict_batch(xs.data(), levels.data(), n, m_old.data(), v_old.data());
  full.predict_batch(xs.data(), levels.data(), n, m_new.data(), v_new.data());
  for (size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(m_old[i], m_new[i], 1e-12);
    EXPECT_NEAR(v_old[i], v_new[i], 1e-12);
  }
  std::vector<double> c_old(n * 3), c_new(n * 3);
  view.cross_covariance_batch(xs.data(), levels.data(), n, xs.data(), levels.data(), 3, c_old.data());
  full.cross_covariance_batch(xs.data(), levels.data(), n, xs.data(), levels.data(), 3, c_new.data());
  for (size_t i = 0; i < c_old.size(); ++i) EXPECT_NEAR(c_old[i], c_new[i], 1e-12);
}

// cross_covariance keeps L⁻¹ K(X, S) of the last point set S per thread
// (entropy search's representers): a repeated call, another model and a
// changed model must each give what a fresh model computes, bit for bit.
TEST(CrossCovarianceCache, NeverServesAnotherOrAStaleFactor) {
  std::vector<uint32_t> levels;
  const auto a = scaled_gp(1.0);
  const std::vector<double> set = query_points(*a, levels);
  const size_t r = levels.size();
  const double x[kDim] = {0.3, 0.6, 0.2};
  auto cov_of = [&](const MultiFidelityGp &gp) {
    std::vector<double> c(r);
    gp.cross_covariance(x, 1, set.data(), levels.data(), r, c.data(), nullptr);
    return c;
  };
  auto fresh = [&](const MultiFidelityGp &like) {  // same data and hyperparameters, never asked before
    MultiFidelityGp gp(kDim, 2);
    gp.set_hyperparameters(like.hyperparameters());
    gp.set_data(like.inputs(), like.levels(), like.targets());
    return cov_of(gp);
  };
  const std::vector<double> first = cov_of(*a);
  EXPECT_EQ(cov_of(*a), first);      // served from the cache
  EXPECT_EQ(fresh(*a), first);       // and equal to a computation from scratch
  const auto b = scaled_gp(2.0);     // other targets, same inputs: another alpha, same L
  Ar1Hyperparameters h = b->hyperparameters();
  h.kernels[0].set_variance(2.0);    // another L
  b->set_hyperparameters(h);
  const std::vector<double> other = cov_of(*b);
  EXPECT_NE(other, first);
  EXPECT_EQ(other, fresh(*b));
  const RowMatrix fewer = a->inputs().topRows(30);  // a changed factor
  const std::vector<uint32_t> fewer_levels(a->levels().begin(), a->levels().begin() + 30);
  const Eigen::VectorXd fewer_y = a->targets().head(30);
  a->set_data(fewer, fewer_levels, fewer_y);
  const std::vector<double> changed = cov_of(*a);
  EXPECT_NE(changed, first);
  EXPECT_EQ(changed, fresh(*a));
}

}  // namespace
}  // namespace mfal::model
