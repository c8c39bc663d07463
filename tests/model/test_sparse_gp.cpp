// The sparse GP (model/sparse_gp.hpp) against the exact GP on the same
// two-level AR1 prior: identical to rounding (1e-9 of the scale; 4e-14
// measured) when every observation is an inducing point; within stated
// tolerances with fewer inducing points than observations on smooth data; at
// every output scale from 1e-4 to 1e4 (both normalise, so every scale must
// agree to the same relative accuracy).
// Titsias's bound lies below the exact log marginal likelihood and rises
// with the nested inducing sets the pivoted Cholesky chooses; gradients
// agree with finite differences; builds are deterministic. The pivoted
// Cholesky and the fit subset are checked on their own.
#include "finite_difference.hpp"
#include "model/fit_subset.hpp"
#include "model/multifidelity_gp.hpp"
#include "model/pivoted_cholesky.hpp"
#include "model/sparse_gp.hpp"

#include <gtest/gtest.h>

#include <array>
#include <iterator>

#include <cmath>
#include <random>
#include <vector>

namespace mfal::model {
namespace {

constexpr size_t kDim = 2;

Ar1Hyperparameters two_level(double lengthscale) {
  Ar1Hyperparameters h(KernelType::Rbf, kDim, 2);
  h.eta[1] = 0.8;
  h.noise = {1e-3, 1e-4};
  h.kernels[0].set_lengthscales(Eigen::VectorXd::Constant(kDim, lengthscale));
  h.kernels[1].set_lengthscales(Eigen::VectorXd::Constant(kDim, 2.0 * lengthscale));
  h.kernels[1].set_variance(0.1);
  return h;
}

struct Data {
  RowMatrix x;
  std::vector<uint32_t> levels;
  Eigen::VectorXd y;
};

// n points in the unit square, every third on the top level, a smooth
// function times `scale`.
Data smooth_data(int n, double scale, uint64_t seed = 5) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Data d{RowMatrix(n, kDim), {}, Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    for (size_t j = 0; j < kDim; ++j) d.x(i, static_cast<long>(j)) = u(rng);
    d.levels.push_back(i % 3 == 0 ? 1u : 0u);
    d.y[i] = scale * (std::sin(3.0 * d.x(i, 0)) + d.x(i, 0) * d.x(i, 1) + 0.2 * d.levels.back());
  }
  return d;
}

MultiFidelityGp exact_of(const Data &d, const Ar1Hyperparameters &h) {
  MultiFidelityGp gp(kDim, 2, KernelType::Rbf);
  gp.set_hyperparameters(h);
  gp.set_data(d.x, d.levels, d.y);
  return gp;
}

SparseGp sparse_of(const Data &d, const Ar1Hyperparameters &h, size_t m) {
  SparseOptions o;
  o.max_inducing = m;
  SparseGp gp(kDim, 2, KernelType::Rbf, o);
  gp.set_hyperparameters(h);
  gp.set_data(d.x, d.levels, d.y);
  return gp;
}

// Query points at both levels, some outside the data's square.
std::vector<std::pair<std::vector<double>, uint32_t>> queries() {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-0.1, 1.1);
  std::vector<std::pair<std::vector<double>, uint32_t>> q;
  for (int i = 0; i < 30; ++i) q.push_back({{u(rng), u(rng)}, i % 2 == 0 ? 1u : 0u});
  return q;
}

// Sparse and exact agree: mean within mean_tol · scale, variance within
// var_tol · scale², gradients likewise (per unit of x).
void expect_close(const Surrogate &sparse, const Surrogate &exact, double scale, double mean_tol, double var_tol) {
  for (const auto &[x, level] : queries()) {
    double ms, vs, me, ve;
    std::vector<double> gms(kDim), gvs(kDim), gme(kDim), gve(kDim);
    sparse.predict(x.data(), level, ms, vs, gms.data(), gvs.data());
    exact.predict(x.data(), level, me, ve, gme.data(), gve.data());
    EXPECT_NEAR(ms, me, mean_tol * scale) << "mean at level " << level;
    EXPECT_NEAR(vs, ve, var_tol * scale * scale) << "variance at level " << level;
    for (size_t j = 0; j < kDim; ++j) {
      EXPECT_NEAR(gms[j], gme[j], 10.0 * mean_tol * scale) << "mean gradient " << j;
      EXPECT_NEAR(gvs[j], gve[j], 10.0 * var_tol * scale * scale) << "variance gradient " << j;
    }
  }
}

class EveryScale : public ::testing::TestWithParam<double> {};

TEST_P(EveryScale, EveryObservationInducingIsTheExactGp) {
  const double scale = GetParam();
  const Data d = smooth_data(60, scale);
  const Ar1Hyperparameters h = two_level(0.3);
  const MultiFidelityGp exact = exact_of(d, h);
  const SparseGp sparse = sparse_of(d, h, 1000);
  ASSERT_EQ(sparse.num_inducing(), 60u);
  expect_close(sparse, exact, scale, 1e-9, 1e-9);
  EXPECT_NEAR(sparse.normalised_variational_bound(), exact.normalised_log_marginal_likelihood(), 1e-6);
  EXPECT_DOUBLE_EQ(sparse.noise_variance(1), exact.noise_variance(1));

  // The joint posterior and cross-covariances (and their batched forms).
  const auto q = queries();
  std::vector<double> xs;
  std::vector<uint32_t> ls;
  for (size_t i = 0; i < 6; ++i) {
    xs.insert(xs.end(), q[i].first.begin(), q[i].first.end());
    ls.push_back(q[i].second);
  }
  std::vector<double> mean_s(6), mean_e(6), cov_s(36), cov_e(36), cc_s(6), cc_e(6), g_s(6 * kDim), g_e(6 * kDim);
  sparse.joint(xs.data(), ls.data(), 6, mean_s.data(), cov_s.data());
  exact.joint(xs.data(), ls.data(), 6, mean_e.data(), cov_e.data());
  for (size_t i = 0; i < 6; ++i) EXPECT_NEAR(mean_s[i], mean_e[i], 1e-7 * scale);
  for (size_t i = 0; i < 36; ++i) EXPECT_NEAR(cov_s[i], cov_e[i], 1e-7 * scale * scale);
  const std::vector<double> x0 = q[10].first;
  sparse.cross_covariance(x0.data(), 1, xs.data(), ls.data(), 6, cc_s.data(), g_s.data());
  exact.cross_covariance(x0.data(), 1, xs.data(), ls.data(), 6, cc_e.data(), g_e.data());
  for (size_t i = 0; i < 6; ++i) EXPECT_NEAR(cc_s[i], cc_e[i], 1e-7 * scale * scale);
  for (size_t i = 0; i < 6 * kDim; ++i) EXPECT_NEAR(g_s[i], g_e[i], 1e-6 * scale * scale);
  std::vector<double> bm(6), bv(6), bc(36);
  sparse.predict_batch(xs.data(), ls.data(), 6, bm.data(), bv.data());
  sparse.cross_covariance_batch(xs.data(), ls.data(), 6, xs.data(), ls.data(), 6, bc.data());
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(bm[i], mean_e[i], 1e-7 * scale);
    EXPECT_NEAR(bv[i], cov_e[i * 7], 1e-7 * scale * scale);
  }
  for (size_t i = 0; i < 36; ++i) EXPECT_NEAR(bc[i], cov_e[i], 1e-7 * scale * scale);
}

// 300 observations, 60 inducing points: on data this smooth the prior
// variance the inducing points leave unexplained is small, and the sparse
// posterior is within 3e-4 of the data's scale (mean) and 3e-6 of its
// square (variance) of the exact one (measured: 7e-5 and 5e-7).
TEST_P(EveryScale, FewInducingPointsStayCloseOnSmoothData) {
  const double scale = GetParam();
  const Data d = smooth_data(300, scale);
  const Ar1Hyperparameters h = two_level(0.5);
  const MultiFidelityGp exact = exact_of(d, h);
  const SparseGp sparse = sparse_of(d, h, 60);
  ASSERT_EQ(sparse.num_inducing(), 60u);
  expect_close(sparse, exact, scale, 3e-4, 3e-6);
  EXPECT_LE(sparse.normalised_variational_bound(), exact.normalised_log_marginal_likelihood());
}

// Too few inducing points for the data (12 for a lengthscale of 0.15): the
// sparse posterior is far from the exact one, so the tolerances above are
// not met by construction.
TEST_P(EveryScale, TooFewInducingPointsAreDetectablyWorse) {
  const double scale = GetParam();
  const Data d = smooth_data(300, scale);
  const Ar1Hyperparameters h = two_level(0.15);
  const MultiFidelityGp exact = exact_of(d, h);
  const SparseGp sparse = sparse_of(d, h, 12);
  double worst = 0.0;
  for (const auto &[x, level] : queries()) {
    double ms, vs, me, ve;
    sparse.predict(x.data(), level, ms, vs, nullptr, nullptr);
    exact.predict(x.data(), level, me, ve, nullptr, nullptr);
    worst = std::max(worst, std::abs(ms - me) / scale);
  }
  EXPECT_GT(worst, 1e-2);
}

INSTANTIATE_TEST_SUITE_P(Scales, EveryScale, ::testing::Values(1e-4, 1.0, 1e4));

TEST(SparseGp, BoundIsBelowTheExactLikelihoodAndRisesWithTheInducingSet) {
  const Data d = smooth_data(150, 1.0, 9);
  const Ar1Hyperparameters h = two_level(0.2);
  const double exact = exact_of(d, h).normalised_log_marginal_likelihood();
  double previous = -HUGE_VAL;
  for (size_t m : {5, 10, 20, 40, 80, 150}) {
    const SparseGp sparse = sparse_of(d, h, m);
    const double bound = sparse.normalised_variational_bound();
    EXPECT_LE(bound, exact + 1e-8) << m << " inducing points";
    EXPECT_GE(bound, previous - 1e-8) << m << " inducing points";  // nested sets: the bound cannot fall
    previous = bound;
  }
  EXPECT_NEAR(previous, exact, 1e-6);
}

TEST(SparseGp, GradientsMatchFiniteDifferences) {
  const Data d = smooth_data(120, 2.0);
  const SparseGp gp = sparse_of(d, two_level(0.25), 30);
  for (const auto &[x, level] : queries()) {
    std::vector<double> gm(kDim), gv(kDim);
    double m, v;
    gp.predict(x.data(), level, m, v, gm.data(), gv.data());
    auto mean_at = [&, l = level](const std::vector<double> &p) {
      double a, b;
      gp.predict(p.data(), l, a, b, nullptr, nullptr);
      return a;
    };
    auto var_at = [&, l = level](const std::vector<double> &p) {
      double a, b;
      gp.predict(p.data(), l, a, b, nullptr, nullptr);
      return b;
    };
    for (size_t j = 0; j < kDim; ++j) {
      EXPECT_NEAR(gm[j], test::central_difference(mean_at, x, j, 1e-6), 1e-5 * (1.0 + std::abs(gm[j])));
      EXPECT_NEAR(gv[j], test::central_difference(var_at, x, j, 1e-6), 1e-5 * (1.0 + std::abs(gv[j])));
    }
    // cross_covariance's gradient in x.
    const std::vector<double> r = {0.3, 0.6};
    const uint32_t rl = 1;
    double c;
    std::vector<double> g(kDim);
    gp.cross_covariance(x.data(), level, r.data(), &rl, 1, &c, g.data());
    auto cov_at = [&, l = level](const std::vector<double> &p) {
      double out;
      gp.cross_covariance(p.data(), l, r.data(), &rl, 1, &out, nullptr);
      return out;
    };
    for (size_t j = 0; j < kDim; ++j)
      EXPECT_NEAR(g[j], test::central_difference(cov_at, x, j, 1e-6), 1e-5 * (1.0 + std::abs(g[j])));
  }
}

TEST(SparseGp, LowestTopLevelObservationsAreInducingPointsAndBuildsRepeat) {
  const Data d = smooth_data(200, 1.0);
  const SparseGp a = sparse_of(d, two_level(0.3), 40), b = sparse_of(d, two_level(0.3), 40);
  ASSERT_EQ(a.inducing_rows(), b.inducing_rows());
  double ma, va, mb, vb;
  const std::vector<double> x = {0.41, 0.77};
  a.predict(x.data(), 1, ma, va, nullptr, nullptr);
  b.predict(x.data(), 1, mb, vb, nullptr, nullptr);
  EXPECT_EQ(ma, mb);
  EXPECT_EQ(va, vb);
  // The 16 lowest top-level observations come first, lowest first.
  std::vector<size_t> top;
  for (size_t i = 0; i < d.levels.size(); ++i)
    if (d.levels[i] == 1) top.push_back(i);
  std::stable_sort(top.begin(), top.end(), [&](size_t p, size_t q) { return d.y[static_cast<long>(p)] < d.y[static_cast<long>(q)]; });
  for (size_t k = 0; k < 16; ++k) EXPECT_EQ(a.inducing_rows()[k], top[k]);
}

TEST(SparseGp, NoDataIsThePriorAndBadInputIsRefused) {
  SparseGp gp(kDim, 2, KernelType::Rbf);
  gp.set_hyperparameters(two_level(0.3));
  const std::vector<double> x = {0.5, 0.5};
  double m, v;
  gp.predict(x.data(), 1, m, v, nullptr, nullptr);
  EXPECT_EQ(m, 0.0);
  EXPECT_NEAR(v, 0.8 * 0.8 + 0.1, 1e-12);
  EXPECT_THROW(gp.predict(x.data(), 2, m, v, nullptr, nullptr), sdk::InvalidArgument);
  Data d = smooth_data(5, 1.0);
  d.y[2] = NAN;
  EXPECT_THROW(gp.set_data(d.x, d.levels, d.y), sdk::InvalidArgument);
  SparseOptions none;
  none.max_inducing = 0;
  EXPECT_THROW(SparseGp(kDim, 2, KernelType::Rbf, none), sdk::InvalidArgument);
}

TEST(PivotedCholesky, FullRankReproducesTheMatrixAndPartialRankItsResidual) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> z;
  const int n = 30;
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = z(rng);
  const Eigen::MatrixXd k = a * a.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
  auto column = [&](size_t i, double *out) { Eigen::Map<Eigen::VectorXd>(out, n) = k.col(static_cast<long>(i)); };
  const PartialCholesky full = pivoted_cholesky(k.diagonal(), column, n, 0.0);
  ASSERT_EQ(full.pivots.size(), static_cast<size_t>(n));
  EXPECT_LT((full.g * full.g.transpose() - k).cwiseAbs().maxCoeff(), 1e-10 * k.diagonal().maxCoeff());
  // The first pivot is the largest diagonal; the pivot rows are lower triangular.
  long first;
  k.diagonal().maxCoeff(&first);
  EXPECT_EQ(full.pivots.front(), static_cast<size_t>(first));
  for (int r = 0; r < n; ++r)
    for (int c = r + 1; c < n; ++c) EXPECT_EQ(full.g(static_cast<long>(full.pivots[r]), c), 0.0);
  // Rank 10 from forced first rows: the residual is diag(K - G Gᵀ).
  const PartialCholesky part = pivoted_cholesky(k.diagonal(), column, 10, 0.0, {7, 3});
  ASSERT_EQ(part.pivots.size(), 10u);
  EXPECT_EQ(part.pivots[0], 7u);
  EXPECT_EQ(part.pivots[1], 3u);
  const Eigen::VectorXd residual = (k - part.g * part.g.transpose()).diagonal();
  for (int i = 0; i < n; ++i) EXPECT_NEAR(part.residual[i], std::max(0.0, residual[i]), 1e-9 * k.diagonal().maxCoeff());
  // A tolerance above every residual stops the factorisation early.
  const PartialCholesky stopped = pivoted_cholesky(k.diagonal(), column, n, k.diagonal().maxCoeff() * 2.0);
  EXPECT_TRUE(stopped.pivots.empty());
}

TEST(FitSubset, SplitsTheBudgetOverTheLevelsAndSpreadsItOverTheRun) {
  std::vector<uint32_t> levels;
  for (int i = 0; i < 1000; ++i) levels.push_back(i % 10 == 0 ? 1u : 0u);  // 100 top, 900 low
  const std::vector<size_t> rows = fit_subset(levels, 2, 300);
  ASSERT_EQ(rows.size(), 300u);
  EXPECT_TRUE(std::is_sorted(rows.begin(), rows.end()));
  size_t top = 0;
  for (size_t r : rows) top += levels[r] == 1;
  EXPECT_EQ(top, 100u);  // the top level has fewer rows than its share: all of them
  EXPECT_LT(rows.front(), 20u);
  EXPECT_GT(rows.back(), 970u);
  // Few rows: all of them.
  EXPECT_EQ(fit_subset(std::vector<uint32_t>(50, 0), 1, 300).size(), 50u);
  // A share of 150 each from two levels of 500.
  std::vector<uint32_t> even;
  for (int i = 0; i < 1000; ++i) even.push_back(static_cast<uint32_t>(i % 2));
  size_t even_top = 0;
  for (size_t r : fit_subset(even, 2, 300)) even_top += even[r];
  EXPECT_EQ(even_top, 150u);
}

// The subset is a uniform sample of the run that barely moves as the data
// grow: one row more changes at most one row in and one out per level, so
// successive refits fit nearly the same data.
TEST(FitSubset, IsAUniformSampleThatGrowsByAtMostOneRowPerRowAdded) {
  std::vector<uint32_t> levels;
  for (int i = 0; i < 3000; ++i) levels.push_back(i % 3 == 0 ? 1u : 0u);
  std::vector<size_t> before = fit_subset(std::vector<uint32_t>(levels.begin(), levels.begin() + 1000), 2, 256);
  size_t changed = 0;
  for (size_t n = 1001; n <= 3000; ++n) {
    const std::vector<size_t> now = fit_subset(std::vector<uint32_t>(levels.begin(), levels.begin() + n), 2, 256);
    ASSERT_EQ(now.size(), 256u);
    std::vector<size_t> gone;
    std::set_difference(before.begin(), before.end(), now.begin(), now.end(), std::back_inserter(gone));
    ASSERT_LE(gone.size(), 1u) << n;
    if (!gone.empty()) {
      EXPECT_EQ(now.back(), n - 1) << n;  // only the new row can push one out
      ++changed;
    }
    before = now;
  }
  // A new row enters with probability 128 / (its level's rows), so about
  // 128 ln(1000 / 334) + 128 ln(2000 / 666) ≈ 281 of the 2,000 rows added do.
  EXPECT_GT(changed, 220u);
  EXPECT_LT(changed, 340u);
  // Uniform over the run: each quarter of the 3,000 rows holds 64 ± 20.
  std::array<int, 4> quarters{};
  for (size_t r : before) ++quarters[r / 750];
  for (int q : quarters) {
    EXPECT_GT(q, 44);
    EXPECT_LT(q, 84);
  }
}

}  // namespace
}  // namespace mfal::model
