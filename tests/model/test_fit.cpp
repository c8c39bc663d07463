// Hyperparameter fitting: the Forrester two-level benchmark (multi-fidelity
// versus a GP on the high level alone), recovery of a known eta from data
// drawn from an AR1 prior, tiny data sets, determinism and the refit policy.
#include "dense_reference.hpp"
#include "model/fit.hpp"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <atomic>
#include <iostream>
#include <random>

namespace mfal::model::test {
namespace {

double forrester_high(double x) { return std::pow(6 * x - 2, 2) * std::sin(12 * x - 4); }
double forrester_low(double x) { return 0.5 * forrester_high(x) + 10 * (x - 0.5) + 5; }

// RMSE of the top-level mean on a 201-point grid of [0, 1].
double high_rmse(const MultiFidelityGp &gp) {
  double sse = 0.0;
  for (int i = 0; i <= 200; ++i) {
    const double x = i / 200.0;
    double mean, var;
    gp.predict(&x, gp.num_levels() - 1, mean, var, nullptr, nullptr);
    sse += std::pow(mean - forrester_high(x), 2);
  }
  return std::sqrt(sse / 201.0);
}

TEST(Fit, ForresterMultiFidelityBeatsHighLevelAlone) {
  const std::vector<double> low_x{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  const std::vector<double> high_x{0.0, 0.4, 0.6, 1.0};
  const Eigen::VectorXd width = Eigen::VectorXd::Ones(1);

  RowMatrix x(15, 1);
  std::vector<uint32_t> levels;
  Eigen::VectorXd y(15);
  for (size_t i = 0; i < 11; ++i) {
    x(i, 0) = low_x[i];
    y[i] = forrester_low(low_x[i]);
    levels.push_back(0);
  }
  for (size_t i = 0; i < 4; ++i) {
    x(11 + i, 0) = high_x[i];
    y[11 + i] = forrester_high(high_x[i]);
    levels.push_back(1);
  }
  MultiFidelityGp mf(1, 2);
  mf.set_data(x, levels, y);
  const FitResult r = fit_hyperparameters(mf, width, {});
  EXPECT_GT(r.starts, 0u);

  MultiFidelityGp single(1, 1);
  single.set_data(x.bottomRows(4), {0, 0, 0, 0}, y.tail(4));
  fit_hyperparameters(single, width, {});

  const double mf_rmse = high_rmse(mf), gp_rmse = high_rmse(single);
  std::cout << "Forrester 11 low + 4 high, RMSE on 201 points: AR1 " << mf_rmse << ", high-only GP " << gp_rmse
            << ", eta " << mf.hyperparameters().eta[1] << "\n";
  ::testing::Test::RecordProperty("ar1_rmse", std::to_string(mf_rmse));
  ::testing::Test::RecordProperty("gp_rmse", std::to_string(gp_rmse));
  EXPECT_LT(mf_rmse, 0.2);  // the high function spans about [-6, 16]
  EXPECT_LT(mf_rmse, 0.2 * gp_rmse);
  // The true relation is f_high = 2 f_low - 20 (x - 0.5) - 10.
  EXPECT_NEAR(mf.hyperparameters().eta[1], 2.0, 0.15);
}

// Draws y at `pts` from the AR1 prior of `h` (dense reference covariance).
Eigen::VectorXd draw_ar1(const Ar1Hyperparameters &h, const std::vector<Point> &pts, std::mt19937_64 &rng) {
  const size_t n = pts.size();
  Eigen::MatrixXd k(n, n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) k(i, j) = ref_cov(h, pts[i], pts[j]) + (i == j ? h.noise[pts[i].level] : 0.0);
  Eigen::LLT<Eigen::MatrixXd> llt(k);
  std::normal_distribution<double> normal;
  Eigen::VectorXd z(n);
  for (size_t i = 0; i < n; ++i) z[i] = normal(rng);
  return llt.matrixL() * z;
}

TEST(Fit, RecoversAKnownEta) {
  // 2-D, two levels, eta = 1.8: 60 low points, 30 high points (nested).
  // Tolerance: |eta_hat - 1.8| < 0.15 on each of three independent draws.
  const size_t d = 2;
  Ar1Hyperparameters truth(KernelType::Rbf, d, 2);
  truth.kernels[0].set_lengthscales(Eigen::Vector2d(0.3, 0.5));
  truth.kernels[1].set_lengthscales(Eigen::Vector2d(0.4, 0.4));
  truth.kernels[1].set_variance(0.1);
  truth.noise = {1e-4, 1e-4};
  truth.eta[1] = 1.8;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Point> pts;
    for (int i = 0; i < 60; ++i) pts.push_back({{u(rng), u(rng)}, 0});
    for (int i = 0; i < 30; ++i) pts.push_back({pts[static_cast<size_t>(i)].x, 1});
    const Eigen::VectorXd y = draw_ar1(truth, pts, rng);
    RowMatrix x(pts.size(), d);
    std::vector<uint32_t> levels;
    for (size_t i = 0; i < pts.size(); ++i) {
      x(i, 0) = pts[i].x[0];
      x(i, 1) = pts[i].x[1];
      levels.push_back(pts[i].level);
    }
    MultiFidelityGp gp(d, 2);
    gp.set_data(x, levels, y);
    FitOptions options;
    options.seed = seed;
    fit_hyperparameters(gp, Eigen::VectorXd::Ones(d), options);
    const double eta = gp.hyperparameters().eta[1];
    std::cout << "eta recovery, draw " << seed << ": fitted " << eta << " (true 1.8)\n";
    EXPECT_NEAR(eta, 1.8, 0.15) << "draw " << seed;
  }
}

TEST(Fit, TinyDataSetsDoNotCollapse) {
  const Eigen::VectorXd width = Eigen::VectorXd::Constant(2, 4.0);
  Eigen::VectorXd lower, upper;
  FitOptions options;
  hyperparameter_bounds(width, 1, options, lower, upper);
  for (int n = 1; n <= 4; ++n) {
    RowMatrix x(n, 2);
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) {
      x(i, 0) = -2.0 + 1.3 * i;
      x(i, 1) = 0.5 * i;
      y[i] = std::sin(x(i, 0)) + 0.1 * i;
    }
    MultiFidelityGp gp(2, 1);
    gp.set_data(x, std::vector<uint32_t>(static_cast<size_t>(n), 0), y);
    fit_hyperparameters(gp, width, options);
    const Kernel &k = gp.hyperparameters().kernels[0];
    for (int j = 0; j < 2; ++j) {
      // Away from the bounds: the prior holds the lengthscale near the box scale.
      EXPECT_GT(std::log(k.lengthscales()[j]), lower[1 + j] + 1.0) << n << " points";
      EXPECT_LT(std::log(k.lengthscales()[j]), upper[1 + j] - 1.0) << n << " points";
    }
    // The GP still interpolates its data (noise not blown up to explain everything).
    for (int i = 0; i < n; ++i) {
      double mean, var;
      gp.predict(x.row(i).data(), 0, mean, var, nullptr, nullptr);
      EXPECT_NEAR(mean, y[i], 0.05 * (1 + std::abs(y[i]))) << n << " points";
    }
  }
}

TEST(Fit, IsDeterministicAndImprovesTheObjective) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RowMatrix x(30, 3);
  Eigen::VectorXd y(30);
  std::vector<uint32_t> levels;
  for (int i = 0; i < 30; ++i) {
    for (int j = 0; j < 3; ++j) x(i, j) = u(rng);
    levels.push_back(i < 20 ? 0 : 1);
    y[i] = std::sin(6 * x(i, 0)) + x(i, 1) * x(i, 2) + (levels.back() ? 0.3 * x(i, 0) : 0.0);
  }
  MultiFidelityGp a(3, 2), b(3, 2);
  a.set_data(x, levels, y);
  b.set_data(x, levels, y);
  const double before = a.normalised_log_marginal_likelihood();
  FitOptions options;
  options.seed = 42;
  const FitResult ra = fit_hyperparameters(a, Eigen::VectorXd::Ones(3), options);
  fit_hyperparameters(b, Eigen::VectorXd::Ones(3), options);
  EXPECT_GT(ra.log_marginal_likelihood, before);
  EXPECT_EQ(ra.starts, options.optimised_starts + 1);
  std::vector<double> pa(a.hyperparameters().packed_size()), pb(pa.size());
  a.hyperparameters().pack(pa.data());
  b.hyperparameters().pack(pb.data());
  EXPECT_EQ(pa, pb);

  // A stop flag that stays false changes nothing, bit for bit; one that is
  // true breaks the fit off and leaves the hyperparameters as they were.
  std::atomic<bool> stop{false};
  options.stop = &stop;
  MultiFidelityGp c(3, 2);
  c.set_data(x, levels, y);
  const FitResult rc = fit_hyperparameters(c, Eigen::VectorXd::Ones(3), options);
  std::vector<double> pc(pa.size());
  c.hyperparameters().pack(pc.data());
  EXPECT_EQ(pc, pa);
  EXPECT_EQ(rc.evaluations, ra.evaluations);
  stop = true;
  MultiFidelityGp d(3, 2);
  d.set_data(x, levels, y);
  std::vector<double> before_fit(pa.size()), after_stop(pa.size());
  d.hyperparameters().pack(before_fit.data());
  EXPECT_THROW(fit_hyperparameters(d, Eigen::VectorXd::Ones(3), options), FitStopped);
  d.hyperparameters().pack(after_stop.data());
  EXPECT_EQ(after_stop, before_fit);
}

// A refit from the previous optimum (from_previous_optimum): on the same
// data it stays at the optimum; on data grown by a few rows it follows the
// optimum to the full start set's there, in a fraction of its evaluations.
TEST(Fit, FromThePreviousOptimumFollowsTheOptimumInFewerEvaluations) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 44;
  RowMatrix x(n, 3);
  Eigen::VectorXd y(n);
  std::vector<uint32_t> levels;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 3; ++j) x(i, j) = u(rng);
    levels.push_back(i % 3 == 0 ? 1 : 0);
    y[i] = std::sin(5 * x(i, 0)) + x(i, 1) * x(i, 2) + (levels.back() ? 0.4 * x(i, 1) : 0.0);
  }
  const Eigen::VectorXd width = Eigen::VectorXd::Ones(3);
  FitOptions full;
  full.seed = 3;
  full.polish_evaluations = FitOptions::kCampaignPolishEvaluations;
  const FitOptions warm = from_previous_optimum(full);
  EXPECT_EQ(warm.optimised_starts, 0u);
  EXPECT_EQ(warm.random_starts, 0u);
  EXPECT_EQ(warm.relative_tolerance, full.polish_tolerance);
  auto packed = [](const MultiFidelityGp &gp) {
    std::vector<double> p(gp.hyperparameters().packed_size());
    gp.hyperparameters().pack(p.data());
    return p;
  };
  auto grown_by = [&](int rows, const Ar1Hyperparameters *start) {
    MultiFidelityGp gp(3, 2);
    if (start) gp.set_hyperparameters(*start);
    gp.set_data(x.topRows(n - 4 + rows), std::vector<uint32_t>(levels.begin(), levels.begin() + n - 4 + rows),
                y.head(n - 4 + rows));
    return gp;
  };
  MultiFidelityGp previous = grown_by(0, nullptr);
  fit_hyperparameters(previous, width, full);
  // The same data: it stays where it was.
  MultiFidelityGp same = grown_by(0, &previous.hyperparameters());
  const FitResult rs = fit_hyperparameters(same, width, warm);
  const std::vector<double> p0 = packed(previous), ps = packed(same);
  for (size_t k = 0; k < p0.size(); ++k) EXPECT_NEAR(ps[k], p0[k], 1e-4) << k;
  EXPECT_LE(rs.evaluations, 30u);
  // Four rows more: the full fit's optimum there, for fewer evaluations.
  MultiFidelityGp cold = grown_by(4, nullptr), hot = grown_by(4, &previous.hyperparameters());
  const FitResult rc = fit_hyperparameters(cold, width, full), rh = fit_hyperparameters(hot, width, warm);
  // The optimum here is flat: the chain's stops 0.0024 nats below the
  // full set's, in a mode 0.03 away in the log hyperparameters (a random
  // start lands O(1) away).
  EXPECT_NEAR(rh.log_posterior, rc.log_posterior, 0.01);
  EXPECT_LT(rh.evaluations, rc.evaluations / 2);
  const std::vector<double> pc = packed(cold), ph = packed(hot);
  for (size_t k = 0; k < pc.size(); ++k) EXPECT_NEAR(ph[k], pc[k], 0.1) << k;
}

}  // namespace
}  // namespace mfal::model::test
