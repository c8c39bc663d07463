// The host model API exercised through its C function table only, the way an
// acquisition plugin sees it: values against the C++ surrogate, status codes
// and last_error on bad calls.
#include "model/model_api.hpp"
#include "model/multifidelity_gp.hpp"

#include <mfal/cpp/model_view.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <thread>

namespace mfal::model {
namespace {

std::shared_ptr<MultiFidelityGp> two_level_gp() {
  auto gp = std::make_shared<MultiFidelityGp>(2, 2);
  Ar1Hyperparameters h(KernelType::Rbf, 2, 2);
  h.eta[1] = 1.5;
  h.noise = {1e-4, 1e-3};
  gp->set_hyperparameters(h);
  RowMatrix x(6, 2);
  x << 0.1, 0.2, 0.5, 0.5, 0.9, 0.1, 0.3, 0.8, 0.1, 0.2, 0.9, 0.1;
  gp->set_data(x, {0, 0, 0, 0, 1, 1}, (Eigen::VectorXd(6) << 1.0, 2.0, 0.5, -1.0, 3.0, 1.5).finished());
  return gp;
}

class ModelApiTest : public ::testing::Test {
 protected:
  std::shared_ptr<MultiFidelityGp> gp = two_level_gp();
  HostModel host{gp, {1.0, 5.0}, {0.0, -1.0}, {1.0, 2.0}};
  const mfal_model_api *api = host.api();
  mfal_model *m = api->model;
};

TEST_F(ModelApiTest, DescribesTheModel) {
  EXPECT_GE(api->struct_size, MFAL_STRUCT_SIZE(mfal_model_api, cross_covariance_batch));
  EXPECT_EQ(api->dim(m), 2u);
  EXPECT_EQ(api->num_levels(m), 2u);
  EXPECT_EQ(api->cost(m, 0), 1.0);
  EXPECT_EQ(api->cost(m, 1), 5.0);
  EXPECT_TRUE(std::isnan(api->cost(m, 2)));
  double lo[2], hi[2];
  api->bounds(m, lo, hi);
  EXPECT_EQ(lo[1], -1.0);
  EXPECT_EQ(hi[1], 2.0);
  EXPECT_NEAR(api->noise_variance(m, 1), 1e-3 * gp->y_std() * gp->y_std(), 1e-15);
  ASSERT_EQ(api->num_observations(m), 6u);
  double x[2], y;
  uint32_t level;
  ASSERT_EQ(api->observation(m, 4, x, &level, &y), MFAL_OK);
  EXPECT_EQ(x[0], 0.1);
  EXPECT_EQ(level, 1u);
  EXPECT_EQ(y, 3.0);  // observation units
  EXPECT_EQ(api->observation(m, 6, x, &level, &y), MFAL_ERR_INVALID_ARGUMENT);
  EXPECT_NE(std::strstr(api->last_error(m), "out of range"), nullptr);
}

TEST_F(ModelApiTest, PredictJointCrossAndSampleAgreeWithTheSurrogate) {
  const double x[2] = {0.4, 0.3};
  double mean, var, gm[2], gv[2];
  ASSERT_EQ(api->predict(m, x, 1, &mean, &var, gm, gv), MFAL_OK);
  double em, ev, egm[2], egv[2];
  gp->predict(x, 1, em, ev, egm, egv);
  EXPECT_EQ(mean, em);
  EXPECT_EQ(var, ev);
  EXPECT_EQ(gm[1], egm[1]);
  EXPECT_EQ(gv[0], egv[0]);
  ASSERT_EQ(api->predict(m, x, 0, &mean, &var, nullptr, nullptr), MFAL_OK);

  const double xs[6] = {0.4, 0.3, 0.4, 0.3, 0.8, 0.9};
  const uint32_t levels[3] = {0, 1, 1};
  double jm[3], jc[9], cc[3], cg[6];
  ASSERT_EQ(api->joint(m, xs, levels, 3, jm, jc), MFAL_OK);
  EXPECT_NEAR(jm[0], mean, 1e-12);
  EXPECT_NEAR(jc[0], var, 1e-12);
  EXPECT_NEAR(jc[1], jc[3], 1e-14);
  ASSERT_EQ(api->cross_covariance(m, x, 0, xs, levels, 3, cc, cg), MFAL_OK);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(cc[j], jc[j], 1e-12);

  std::vector<double> s1(4 * 3), s2(4 * 3);
  ASSERT_EQ(api->sample(m, xs, levels, 3, 4, 99, s1.data()), MFAL_OK);
  ASSERT_EQ(api->sample(m, xs, levels, 3, 4, 99, s2.data()), MFAL_OK);
  EXPECT_EQ(s1, s2);
}

TEST_F(ModelApiTest, IncumbentIsTheBestTopLevelObservation) {
  double x[2], mean;
  ASSERT_EQ(api->incumbent(m, x, &mean), MFAL_OK);
  // Top-level observations: y = 3.0 at (0.1, 0.2) and 1.5 at (0.9, 0.1).
  EXPECT_EQ(x[0], 0.9);
  EXPECT_EQ(x[1], 0.1);
  EXPECT_NEAR(mean, 1.5, 0.05);

  auto empty = std::make_shared<MultiFidelityGp>(2, 2);
  HostModel none(empty, {1.0, 5.0}, {0.0, 0.0}, {1.0, 1.0});
  EXPECT_EQ(none.api()->incumbent(none.api()->model, x, &mean), MFAL_ERR_STATE);
  EXPECT_NE(std::strlen(none.api()->last_error(none.api()->model)), 0u);
}

TEST_F(ModelApiTest, BadArgumentsReturnStatusesNotExceptions) {
  const double nan_x[2] = {NAN, 0.0}, x[2] = {0.5, 0.5};
  double mean, var;
  EXPECT_EQ(api->predict(m, nan_x, 0, &mean, &var, nullptr, nullptr), MFAL_ERR_INVALID_ARGUMENT);
  EXPECT_NE(std::strstr(api->last_error(m), "not finite"), nullptr);
  EXPECT_EQ(api->predict(m, x, 7, &mean, &var, nullptr, nullptr), MFAL_ERR_INVALID_ARGUMENT);
  EXPECT_NE(std::strstr(api->last_error(m), "level 7"), nullptr);
  EXPECT_EQ(api->predict(m, nullptr, 0, &mean, &var, nullptr, nullptr), MFAL_ERR_INVALID_ARGUMENT);
  const uint32_t bad_levels[1] = {3};
  double c;
  EXPECT_EQ(api->cross_covariance(m, x, 0, x, bad_levels, 1, &c, nullptr), MFAL_ERR_INVALID_ARGUMENT);
  EXPECT_TRUE(std::isnan(api->noise_variance(m, 5)));
}

TEST_F(ModelApiTest, TheSdkModelViewWorksOnTheTable) {
  sdk::ModelView view(api);
  EXPECT_EQ(view.top_level(), 1u);
  std::vector<double> x;
  double mean;
  ASSERT_TRUE(view.incumbent(x, mean));
  EXPECT_EQ(x.size(), 2u);
  const double bad[2] = {0.5, INFINITY};
  double v;
  EXPECT_THROW(view.predict(bad, 0, mean, v), sdk::Error);
}

TEST(HostModelConstruction, RejectsInconsistentCostsAndBounds) {
  auto gp = std::make_shared<MultiFidelityGp>(2, 2);
  EXPECT_THROW(HostModel(gp, {1.0}, {0, 0}, {1, 1}), sdk::InvalidArgument);
  EXPECT_THROW(HostModel(gp, {1.0, -1.0}, {0, 0}, {1, 1}), sdk::InvalidArgument);
  EXPECT_THROW(HostModel(gp, {1.0, 5.0}, {0}, {1}), sdk::InvalidArgument);
  EXPECT_THROW(HostModel(gp, {1.0, 5.0}, {0, 1}, {1, 1}), sdk::InvalidArgument);
}

}  // namespace
}  // namespace mfal::model

namespace mfal::model {
namespace {

// The table's functions are [thread-safe]: two threads predicting at once
// (each with its own scratch space) get exactly the single-threaded answers.
TEST(ModelApiThreads, ConcurrentPredictsMatchSequentialOnes) {
  auto gp = two_level_gp();
  HostModel host(gp, {1.0, 5.0}, {0.0, 0.0}, {1.0, 1.0});
  const mfal_model_api *api = host.api();
  const size_t count = 2000;
  std::vector<double> xs(2 * count), expected(count), got_a(count), got_b(count);
  for (size_t i = 0; i < count; ++i) {
    xs[2 * i] = (i % 37) / 37.0;
    xs[2 * i + 1] = (i % 11) / 11.0;
    double v;
    gp->predict(&xs[2 * i], i % 2, expected[i], v, nullptr, nullptr);
  }
  auto work = [&](std::vector<double> &out) {
    for (size_t i = 0; i < count; ++i) {
      double v, g[2];
      if (api->predict(api->model, &xs[2 * i], static_cast<uint32_t>(i % 2), &out[i], &v, g, nullptr) != MFAL_OK)
        out[i] = NAN;
    }
  };
  std::thread a(work, std::ref(got_a)), b(work, std::ref(got_b));
  a.join();
  b.join();
  EXPECT_EQ(got_a, expected);
  EXPECT_EQ(got_b, expected);
}

}  // namespace
}  // namespace mfal::model
