// Fantasies by a low-rank update (appended) against refactorising from
// scratch, at output scales 1e-4, 1 and 1e4, for one and several appended
// rows, including a row at a point already observed:
// - the exact GP against set_data on all the rows: log marginal likelihood
//   and posterior (means, variances, gradients) to 1e-10 relative; a model
//   whose factor needed jitter refactorises instead;
// - the sparse GP against a dense long-double evaluation of the same
//   DTC/VFE posterior on the inducing set it reports (1e-10 relative), and,
//   when every observation is an inducing point, against the exact GP of
//   all the rows; a fantasy where no inducing point was becomes one, so the
//   variance there falls to the noise.
// posterior_mean is predict's mean bit for bit in both GPs, and the
// incumbent search that uses it finds the lowest top-level mean.
#include "model/multifidelity_gp.hpp"
#include "model/sparse_gp.hpp"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace mfal::model {
namespace {

constexpr size_t kAppendDim = 3;

Ar1Hyperparameters appended_prior(double noise) {
  Ar1Hyperparameters h(KernelType::Rbf, kAppendDim, 2);
  h.eta[1] = 0.7;
  h.noise = {noise, 0.1 * noise};
  h.kernels[0].set_lengthscales(Eigen::VectorXd::Constant(kAppendDim, 0.4));
  h.kernels[1].set_lengthscales(Eigen::VectorXd::Constant(kAppendDim, 0.8));
  h.kernels[1].set_variance(0.2);
  return h;
}

struct Rows {
  RowMatrix x;
  std::vector<uint32_t> levels;
  Eigen::VectorXd y;
};

Rows random_rows(int n, double scale, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Rows r{RowMatrix(n, kAppendDim), {}, Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    for (size_t j = 0; j < kAppendDim; ++j) r.x(i, static_cast<long>(j)) = u(rng);
    r.levels.push_back(i % 3 == 0 ? 1u : 0u);
    r.y[i] = scale * (std::cos(4.0 * r.x(i, 0)) + r.x(i, 1) * r.x(i, 2) - 0.3 * r.levels.back());
  }
  return r;
}

Rows joined(const Rows &a, const Rows &b) {
  Rows r{RowMatrix(a.x.rows() + b.x.rows(), kAppendDim), a.levels, Eigen::VectorXd(a.y.size() + b.y.size())};
  r.x << a.x, b.x;
  r.levels.insert(r.levels.end(), b.levels.begin(), b.levels.end());
  r.y << a.y, b.y;
  return r;
}

MultiFidelityGp gp_on(const Rows &r, const Ar1Hyperparameters &h) {
  MultiFidelityGp gp(kAppendDim, 2);
  gp.set_hyperparameters(h);
  gp.set_data(r.x, r.levels, r.y);
  return gp;
}

// Relative agreement: |a - b| ≤ tol · reference magnitude.
void expect_same_posterior(const MultiFidelityGp &a, const MultiFidelityGp &b, double scale, double tol) {
  ASSERT_EQ(a.num_observations(), b.num_observations());
  EXPECT_EQ(a.jitter(), b.jitter());
  EXPECT_NEAR(a.y_mean(), b.y_mean(), tol * scale);
  EXPECT_NEAR(a.log_marginal_likelihood(), b.log_marginal_likelihood(),
              tol * std::abs(b.log_marginal_likelihood()));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  for (int t = 0; t < 25; ++t) {
    const std::vector<double> x{u(rng), u(rng), u(rng)};
    const uint32_t level = static_cast<uint32_t>(t % 2);
    double ma, va, mb, vb;
    std::vector<double> gma(kAppendDim), gva(kAppendDim), gmb(kAppendDim), gvb(kAppendDim);
    a.predict(x.data(), level, ma, va, gma.data(), gva.data());
    b.predict(x.data(), level, mb, vb, gmb.data(), gvb.data());
    const double prior_var = b.prior()(x.data(), level, x.data(), level) * b.y_std() * b.y_std();
    EXPECT_NEAR(ma, mb, tol * scale) << "mean at point " << t;
    EXPECT_NEAR(va, vb, tol * prior_var) << "variance at point " << t;
    for (size_t j = 0; j < kAppendDim; ++j) {
      EXPECT_NEAR(gma[j], gmb[j], 10.0 * tol * scale) << "mean gradient at point " << t;
      EXPECT_NEAR(gva[j], gvb[j], 10.0 * tol * prior_var) << "variance gradient at point " << t;
    }
  }
}

class AppendedAtScale : public ::testing::TestWithParam<double> {};

TEST_P(AppendedAtScale, GrowingTheFactorIsRefactorisingFromScratch) {
  const double scale = GetParam();
  const Ar1Hyperparameters h = appended_prior(1e-4);
  const Rows base = random_rows(45, scale, 11);
  const MultiFidelityGp gp = gp_on(base, h);
  ASSERT_EQ(gp.jitter(), 0.0);
  for (int k : {1, 6}) {
    Rows more = random_rows(k, 1.3 * scale, 20 + static_cast<uint64_t>(k));
    if (k > 1) more.x.row(1) = base.x.row(4);  // a point already observed, at its level
    if (k > 1) more.levels[1] = base.levels[4];
    const std::shared_ptr<MultiFidelityGp> grown = gp.appended(more.x, more.levels, more.y);
    const MultiFidelityGp scratch = gp_on(joined(base, more), h);
    expect_same_posterior(*grown, scratch, scale, 1e-10);
    // The appended rows are observations like the others.
    std::vector<double> x(kAppendDim);
    uint32_t level;
    double y;
    grown->observation(static_cast<size_t>(45 + k - 1), x.data(), level, y);
    EXPECT_EQ(y, more.y[k - 1]);
    EXPECT_EQ(level, more.levels.back());
  }
  // The source model is unchanged.
  EXPECT_EQ(gp.num_observations(), 45u);
}

// The DTC/VFE posterior (Titsias 2009; Quiñonero-Candela & Rasmussen 2005)
// on the model's own inducing rows, from explicit matrices in long double:
// mean = μ + σ k_xu Σ⁻¹ K_uf Λ⁻¹ y_n, var = σ² (k** - k_xu K_uu⁻¹ k_ux +
// k_xu Σ⁻¹ k_ux), Σ = K_uu + K_uf Λ⁻¹ K_fu.
void expect_dtc_posterior(const SparseGp &gp, const Rows &r, double scale, double tol) {
  using LMat = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  using LVec = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
  const Ar1Covariance cov(gp.hyperparameters());
  const std::vector<size_t> &u = gp.inducing_rows();
  const Eigen::Index m = static_cast<Eigen::Index>(u.size()), n = r.x.rows();
  ASSERT_EQ(static_cast<Eigen::Index>(gp.num_observations()), n);
  auto k = [&](const double *a, uint32_t la, const double *b, uint32_t lb) {
    return static_cast<long double>(cov(a, la, b, lb));
  };
  LMat kuu(m, m), kuf(m, n);
  for (Eigen::Index a = 0; a < m; ++a) {
    const auto ra = static_cast<Eigen::Index>(u[static_cast<size_t>(a)]);
    for (Eigen::Index b = 0; b < m; ++b) {
      const auto rb = static_cast<Eigen::Index>(u[static_cast<size_t>(b)]);
      kuu(a, b) = k(r.x.row(ra).data(), r.levels[static_cast<size_t>(ra)], r.x.row(rb).data(),
                    r.levels[static_cast<size_t>(rb)]);
    }
    for (Eigen::Index i = 0; i < n; ++i)
      kuf(a, i) = k(r.x.row(ra).data(), r.levels[static_cast<size_t>(ra)], r.x.row(i).data(),
                    r.levels[static_cast<size_t>(i)]);
  }
  LVec inv_noise(n), yn(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    inv_noise[i] = 1.0L / static_cast<long double>(gp.hyperparameters().noise[r.levels[static_cast<size_t>(i)]]);
    yn[i] = (static_cast<long double>(r.y[i]) - gp.y_mean()) / gp.y_std();
  }
  const LMat sigma = kuu + kuf * inv_noise.asDiagonal() * kuf.transpose();
  const Eigen::LLT<LMat> sigma_f(sigma), kuu_f(kuu);
  ASSERT_EQ(sigma_f.info(), Eigen::Success);
  ASSERT_EQ(kuu_f.info(), Eigen::Success);
  const LVec weights = sigma_f.solve(kuf * inv_noise.cwiseProduct(yn));
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> uni(-0.2, 1.2);
  for (int t = 0; t < 25; ++t) {
    const std::vector<double> x{uni(rng), uni(rng), uni(rng)};
    const uint32_t level = static_cast<uint32_t>(t % 2);
    LVec kx(m);
    for (Eigen::Index a = 0; a < m; ++a) {
      const auto ra = static_cast<Eigen::Index>(u[static_cast<size_t>(a)]);
      kx[a] = k(x.data(), level, r.x.row(ra).data(), r.levels[static_cast<size_t>(ra)]);
    }
    const long double prior = k(x.data(), level, x.data(), level);
    const long double s = gp.y_std();
    const auto ref_mean = static_cast<double>(gp.y_mean() + s * kx.dot(weights));
    const auto ref_var = static_cast<double>(s * s * (prior - kx.dot(kuu_f.solve(kx)) + kx.dot(sigma_f.solve(kx))));
    double mean, var;
    gp.predict(x.data(), level, mean, var, nullptr, nullptr);
    EXPECT_NEAR(mean, ref_mean, tol * scale) << "mean at point " << t;
    EXPECT_NEAR(var, ref_var, tol * static_cast<double>(s * s * prior)) << "variance at point " << t;
  }
}

SparseGp sparse_on(const Rows &r, const Ar1Hyperparameters &h, size_t m) {
  SparseOptions o;
  o.max_inducing = m;
  SparseGp gp(kAppendDim, 2, KernelType::Rbf, o);
  gp.set_hyperparameters(h);
  gp.set_data(r.x, r.levels, r.y);
  return gp;
}

TEST_P(AppendedAtScale, GrowingTheSparseFactorIsTheDtcPosteriorOnItsInducingSet) {
  const double scale = GetParam();
  const Ar1Hyperparameters h = appended_prior(1e-4);
  const Rows base = random_rows(60, scale, 12);
  const SparseGp gp = sparse_on(base, h, 20);
  ASSERT_EQ(gp.num_inducing(), 20u);
  expect_dtc_posterior(gp, base, scale, 1e-10);  // the reference itself, on the build
  for (int k : {1, 6}) {
    Rows more = random_rows(k, 1.3 * scale, 30 + static_cast<uint64_t>(k));
    if (k > 1) more.x.row(1) = base.x.row(static_cast<Eigen::Index>(gp.inducing_rows()[3]));
    if (k > 1) more.levels[1] = base.levels[gp.inducing_rows()[3]];
    const std::shared_ptr<SparseGp> grown = gp.appended(more.x, more.levels, more.y);
    // The source's inducing points first, then new rows; never the row at
    // an inducing point's place (nothing of it is left unexplained).
    ASSERT_GT(grown->num_inducing(), gp.num_inducing());
    for (size_t j = 0; j < gp.num_inducing(); ++j) EXPECT_EQ(grown->inducing_rows()[j], gp.inducing_rows()[j]);
    for (size_t j = gp.num_inducing(); j < grown->num_inducing(); ++j) {
      EXPECT_GE(grown->inducing_rows()[j], 60u);
      EXPECT_NE(grown->inducing_rows()[j], 61u);
    }
    expect_dtc_posterior(*grown, joined(base, more), scale, 1e-10);
  }
}

TEST_P(AppendedAtScale, EveryObservationInducingStaysTheExactGp) {
  const double scale = GetParam();
  const Ar1Hyperparameters h = appended_prior(1e-4);
  const Rows base = random_rows(45, scale, 13);
  const SparseGp gp = sparse_on(base, h, 1000);
  ASSERT_EQ(gp.num_inducing(), 45u);
  Rows more = random_rows(6, scale, 40);
  more.x.row(2) = base.x.row(7);  // already observed: explained, not an inducing point
  more.levels[2] = base.levels[7];
  const std::shared_ptr<SparseGp> grown = gp.appended(more.x, more.levels, more.y);
  EXPECT_EQ(grown->num_inducing(), 50u);
  const MultiFidelityGp exact = gp_on(joined(base, more), h);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  for (int t = 0; t < 25; ++t) {
    const std::vector<double> x{u(rng), u(rng), u(rng)};
    const uint32_t level = static_cast<uint32_t>(t % 2);
    double ms, vs, me, ve;
    grown->predict(x.data(), level, ms, vs, nullptr, nullptr);
    exact.predict(x.data(), level, me, ve, nullptr, nullptr);
    const double prior_var = exact.prior()(x.data(), level, x.data(), level) * exact.y_std() * exact.y_std();
    EXPECT_NEAR(ms, me, 1e-9 * scale);
    EXPECT_NEAR(vs, ve, 1e-9 * prior_var);
  }
  EXPECT_NEAR(grown->normalised_variational_bound(), exact.normalised_log_marginal_likelihood(), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Scales, AppendedAtScale, ::testing::Values(1e-4, 1.0, 1e4));

// Campaigns append each iteration's results to the model of the last
// refit, and a resumed run appends them all at once: the same model, bit
// for bit.
TEST(Appended, SparseRowsAppendedInStepsAreTheRowsAppendedAtOnce) {
  const Ar1Hyperparameters h = appended_prior(1e-6);
  const Rows base = random_rows(60, 2.0, 15);
  const SparseGp gp = sparse_on(base, h, 20);
  const Rows more = random_rows(5, 2.0, 60);
  const std::shared_ptr<SparseGp> once = gp.appended(more.x, more.levels, more.y);
  std::shared_ptr<SparseGp> steps = gp.appended(more.x.topRows(2), {more.levels[0], more.levels[1]}, more.y.head(2));
  steps = steps->appended(more.x.bottomRows(3), {more.levels[2], more.levels[3], more.levels[4]}, more.y.tail(3));
  EXPECT_EQ(once->inducing_rows(), steps->inducing_rows());
  EXPECT_EQ(once->normalised_variational_bound(), steps->normalised_variational_bound());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int t = 0; t < 10; ++t) {
    const std::vector<double> x{u(rng), u(rng), u(rng)};
    double m1, v1, m2, v2;
    std::vector<double> g1(kAppendDim), g2(kAppendDim);
    once->predict(x.data(), 1, m1, v1, g1.data(), nullptr);
    steps->predict(x.data(), 1, m2, v2, g2.data(), nullptr);
    EXPECT_EQ(m1, m2);
    EXPECT_EQ(v1, v2);
    EXPECT_EQ(g1, g2);
  }
}

TEST(Appended, ASparseFantasyWhereNoInducingPointWasLowersTheVarianceThere) {
  const Ar1Hyperparameters h = appended_prior(1e-6);
  const Rows base = random_rows(60, 1.0, 14);
  const SparseGp gp = sparse_on(base, h, 20);
  Rows far = random_rows(1, 1.0, 50);
  far.x.row(0) << 1.8, -0.7, 1.5;  // outside the data's cube: nothing explains it
  far.levels[0] = 1;
  double mean, before, after;
  gp.predict(far.x.row(0).data(), 1, mean, before, nullptr, nullptr);
  const std::shared_ptr<SparseGp> grown = gp.appended(far.x, far.levels, Eigen::VectorXd::Constant(1, mean));
  grown->predict(far.x.row(0).data(), 1, mean, after, nullptr, nullptr);
  EXPECT_EQ(grown->num_inducing(), 21u);
  EXPECT_LT(after, 1e-3 * before);
}

TEST(Appended, AFactorThatNeededJitterRefactorises) {
  // Duplicated rows at the noise floor: K is singular, the factor needs
  // jitter, and growing it would carry the old jitter onto new rows.
  const Ar1Hyperparameters h = appended_prior(1e-30);
  Rows base = random_rows(20, 1.0, 4);
  for (int i = 10; i < 20; ++i) {
    base.x.row(i) = base.x.row(i - 10);
    base.levels[static_cast<size_t>(i)] = base.levels[static_cast<size_t>(i - 10)];
    base.y[i] = base.y[i - 10];
  }
  const MultiFidelityGp gp = gp_on(base, h);
  ASSERT_GT(gp.jitter(), 0.0);
  const Rows more = random_rows(3, 1.0, 9);
  const MultiFidelityGp scratch = gp_on(joined(base, more), h);
  const std::shared_ptr<MultiFidelityGp> grown = gp.appended(more.x, more.levels, more.y);
  EXPECT_EQ(grown->jitter(), scratch.jitter());
  expect_same_posterior(*grown, scratch, 1.0, 1e-12);
}

TEST(PosteriorMean, IsPredictsMeanBitForBitAndFindsTheIncumbent) {
  const Rows r = random_rows(80, 3.0, 8);
  const Ar1Hyperparameters h = appended_prior(1e-6);
  const MultiFidelityGp exact = gp_on(r, h);
  SparseOptions o;
  o.max_inducing = 30;
  SparseGp sparse(kAppendDim, 2, KernelType::Rbf, o);
  sparse.set_hyperparameters(h);
  sparse.set_data(r.x, r.levels, r.y);
  for (const Surrogate *s : {static_cast<const Surrogate *>(&exact), static_cast<const Surrogate *>(&sparse)}) {
    double lowest = HUGE_VAL;
    std::vector<double> lowest_x;
    for (Eigen::Index i = 0; i < r.x.rows(); ++i) {
      const uint32_t level = r.levels[static_cast<size_t>(i)];
      double mean, var;
      s->predict(r.x.row(i).data(), level, mean, var, nullptr, nullptr);
      EXPECT_EQ(s->posterior_mean(r.x.row(i).data(), level), mean);
      if (level == 1 && mean < lowest) {
        lowest = mean;
        lowest_x.assign(r.x.row(i).data(), r.x.row(i).data() + kAppendDim);
      }
    }
    std::vector<double> x(kAppendDim);
    double mean = 0.0;
    ASSERT_TRUE(find_incumbent(*s, x.data(), mean));
    EXPECT_EQ(mean, lowest);
    EXPECT_EQ(x, lowest_x);
  }
}

}  // namespace
}  // namespace mfal::model
