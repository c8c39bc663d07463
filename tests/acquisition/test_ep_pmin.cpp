// EP p_min against brute-force Monte Carlo, the frozen-site update against
// the general closed form, and the Gauss-Hermite rule against known moments.
#include "ep_pmin.hpp"
#include "frozen_update.hpp"
#include "innovation_information.hpp"
#include "quadrature.hpp"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace acq = mfal::plugins::acquisition;

namespace {

double gaussian(std::mt19937_64 &rng) {
  // Box-Muller from raw bits (deterministic across standard libraries).
  const double u1 = (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

// A GP-like joint: RBF covariance over random 1-D locations, random means.
void random_case(int n, uint64_t seed, Eigen::VectorXd &mu, Eigen::MatrixXd &sigma) {
  std::mt19937_64 rng(seed);
  Eigen::VectorXd t(n);
  for (int i = 0; i < n; ++i) t[i] = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  const double ell = 0.1 + 0.4 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  mu.resize(n);
  sigma.resize(n, n);
  for (int i = 0; i < n; ++i) {
    mu[i] = 0.5 * gaussian(rng);
    for (int j = 0; j < n; ++j) sigma(i, j) = std::exp(-0.5 * std::pow((t[i] - t[j]) / ell, 2));
  }
  sigma.diagonal().array() += 0.05;  // as if each value had a little independent uncertainty
}

Eigen::VectorXd monte_carlo_pmin(const Eigen::VectorXd &mu, const Eigen::MatrixXd &sigma, int samples, uint64_t seed) {
  const int n = static_cast<int>(mu.size());
  const Eigen::MatrixXd l = Eigen::LLT<Eigen::MatrixXd>(sigma).matrixL();
  std::mt19937_64 rng(seed);
  Eigen::VectorXd counts = Eigen::VectorXd::Zero(n), z(n);
  for (int s = 0; s < samples; ++s) {
    for (int i = 0; i < n; ++i) z[i] = gaussian(rng);
    const Eigen::VectorXd f = mu + l * z;
    int k;
    f.minCoeff(&k);
    counts[k] += 1.0;
  }
  return counts / samples;
}

}  // namespace

TEST(EpPmin, SumsToOne) {
  for (int n : {2, 3, 5, 10, 40}) {
    Eigen::VectorXd mu;
    Eigen::MatrixXd sigma;
    random_case(n, 100 + n, mu, sigma);
    const acq::PminResult r = acq::ep_pmin(mu, sigma);
    EXPECT_NEAR(r.log_p.array().exp().sum(), 1.0, 1e-12) << "n = " << n;
    EXPECT_TRUE((r.log_p.array() <= 1e-12).all());
  }
}

TEST(EpPmin, TwoPointsIsExact) {
  // P[f_0 < f_1] = Phi((mu_1 - mu_0) / sqrt(var(f_1 - f_0))): one site, EP is exact.
  Eigen::VectorXd mu(2);
  mu << 0.3, -0.2;
  Eigen::MatrixXd sigma(2, 2);
  sigma << 1.0, 0.4, 0.4, 0.7;
  const acq::PminResult r = acq::ep_pmin(mu, sigma);
  const double exact = 0.5 * std::erfc(-(mu[1] - mu[0]) / std::sqrt(1.0 + 0.7 - 0.8) / std::sqrt(2.0));
  EXPECT_NEAR(std::exp(r.log_p[0]), exact, 1e-9);
}

TEST(EpPmin, IndependentIdenticalIsUniform) {
  const int n = 6;
  const acq::PminResult r = acq::ep_pmin(Eigen::VectorXd::Zero(n), Eigen::MatrixXd::Identity(n, n));
  for (int k = 0; k < n; ++k) EXPECT_NEAR(std::exp(r.log_p[k]), 1.0 / n, 1e-9);
}

// Stated tolerance: EP's p_min is within 0.025 (absolute, per point) of a
// 200 000-sample Monte Carlo estimate (standard error <= 0.0012) on these
// correlated 3-10 point cases.
TEST(EpPmin, MatchesMonteCarlo) {
  double worst = 0.0;
  for (int n = 3; n <= 10; ++n) {
    for (uint64_t seed : {1u, 2u, 3u}) {
      Eigen::VectorXd mu;
      Eigen::MatrixXd sigma;
      random_case(n, 1000 * n + seed, mu, sigma);
      const Eigen::VectorXd ep = acq::ep_pmin(mu, sigma).log_p.array().exp();
      const Eigen::VectorXd mc = monte_carlo_pmin(mu, sigma, 200000, seed);
      const double err = (ep - mc).cwiseAbs().maxCoeff();
      worst = std::max(worst, err);
      EXPECT_LT(err, 0.025) << "n = " << n << ", seed = " << seed << "\nEP " << ep.transpose() << "\nMC "
                           << mc.transpose();
    }
  }
  RecordProperty("worst_abs_error", std::to_string(worst));
  std::printf("EP vs Monte Carlo: worst absolute error %.4f\n", worst);
}

// p_min does not depend on the unit of the values: EP on (s mu, s² Sigma)
// gives the same probabilities as on (mu, Sigma) for s = 1e-6 ... 1e6, and
// both match Monte Carlo on 20 correlated points (200 000 samples, standard
// error <= 0.0012 per point). Before EP standardised its input, the largest
// error was 0.10 at s = 30, 0.25 at 100 and 0.40 at 1000.
TEST(EpPmin, ScaleInvariantAgainstMonteCarlo) {
  for (uint64_t seed : {11u, 12u}) {
    Eigen::VectorXd mu;
    Eigen::MatrixXd sigma;
    random_case(20, seed, mu, sigma);
    const Eigen::VectorXd mc = monte_carlo_pmin(mu, sigma, 200000, seed);
    const Eigen::VectorXd unit = acq::ep_pmin(mu, sigma).log_p.array().exp();
    for (int e = -6; e <= 6; ++e) {
      const double s = std::pow(10.0, e);
      const Eigen::VectorXd offset = Eigen::VectorXd::Constant(20, 3.0 * s);  // a shift must not matter either
      const Eigen::VectorXd ep = acq::ep_pmin(s * mu + offset, s * s * sigma).log_p.array().exp();
      const double err = (ep - mc).cwiseAbs().maxCoeff();
      std::printf("seed %d scale 1e%+d: EP vs Monte Carlo max error %.4f\n", int(seed), e, err);
      EXPECT_LT(err, 0.01) << "scale 1e" << e;
      EXPECT_LT((ep - unit).cwiseAbs().maxCoeff(), 1e-9) << "scale 1e" << e;
    }
  }
}

TEST(EpPmin, FrozenLogZReproducesEp) {
  Eigen::VectorXd mu;
  Eigen::MatrixXd sigma;
  random_case(7, 77, mu, sigma);
  const acq::PminResult r = acq::ep_pmin(mu, sigma);
  for (const auto &s : r.sites)
    if (!s.failed) EXPECT_NEAR(acq::frozen_log_z(s, mu, sigma), s.log_z, 1e-12);
}

// The O(N) per-innovation formula equals the general closed form at the
// updated (mu + c w, Sigma - c c') for a genuine observation update; at
// entropy search's default N = 40 too, where a factor's live sites span
// several blocks of the triangular product (frozen_update.cpp), the last
// one partly padding.
TEST(FrozenPmin, RankOneFormulaMatchesClosedForm) {
  for (const int n : {8, 40}) {
    Eigen::VectorXd mu;
    Eigen::MatrixXd sigma;
    random_case(n, n == 8 ? 4242 : 4040, mu, sigma);
    const acq::PminResult ep = acq::ep_pmin(mu, sigma);
    const acq::FrozenPmin frozen(ep, mu, sigma);
    int widest = 0;
    for (const acq::MinSites &s : ep.sites)
      if (!s.failed) widest = std::max(widest, static_cast<int>((s.precision.array() != 0.0).count()));
    if (n == 40) ASSERT_GT(widest, 17);  // more than two blocks of 8 rows
    std::mt19937_64 rng(9);
    for (int trial = 0; trial < 3; ++trial) {
      Eigen::VectorXd a(n);
      for (int i = 0; i < n; ++i) a[i] = gaussian(rng);
      const double noise = 0.01 + 0.5 * trial;
      const Eigen::VectorXd c = sigma * a / std::sqrt(a.dot(sigma * a) + noise);
      acq::FrozenPmin::Update u;
      frozen.update(c, u);
      ASSERT_GT(u.size(), 0);
      for (double w : {-1.7, 0.0, 0.4, 2.5}) {
        const Eigen::VectorXd mu2 = mu + c * w;
        const Eigen::MatrixXd sigma2 = sigma - c * c.transpose();
        for (int i = 0; i < u.size(); ++i) {
          const int k = u.factor[static_cast<size_t>(i)];
          EXPECT_NEAR(u.log_z_at(i, w), acq::frozen_log_z(ep.sites[k], mu2, sigma2), 1e-8)
              << "n " << n << " k " << k << " w " << w;
        }
      }
    }
  }
}

// The same at output scales 1e-6 … 1e6, on a joint where EP removes sites
// (precision 0: left out of the factor) and some factors fail (left out of
// the update): every live factor is still in the update, and equal to the
// closed form over all N - 1 sites.
TEST(FrozenPmin, LiveSitesOnlyMatchClosedFormAtEveryScale) {
  const int n = 16;
  Eigen::VectorXd mu0;
  Eigen::MatrixXd sigma0;
  random_case(n, 78, mu0, sigma0);
  mu0 *= 2.0;  // spread the means: 12 of 225 live factors' sites dropped, 1 factor of 16 failed
  std::mt19937_64 rng(13);
  Eigen::VectorXd a(n);
  for (int i = 0; i < n; ++i) a[i] = gaussian(rng);
  for (double scale : {1e-6, 1e-3, 1.0, 1e3, 1e6}) {
    const Eigen::VectorXd mu = mu0 * scale;
    const Eigen::MatrixXd sigma = sigma0 * (scale * scale);
    const acq::PminResult ep = acq::ep_pmin(mu, sigma);
    int dropped = 0, failed = 0;
    for (const acq::MinSites &s : ep.sites) {
      failed += s.failed;
      if (!s.failed) dropped += static_cast<int>((s.precision.array() == 0.0).count());
    }
    ASSERT_GT(dropped, 0) << "scale " << scale;
    ASSERT_GT(failed, 0) << "scale " << scale;
    const acq::FrozenPmin frozen(ep, mu, sigma);
    const Eigen::VectorXd c = sigma * a / std::sqrt(a.dot(sigma * a) + 0.1 * scale * scale);
    acq::FrozenPmin::Update u;
    frozen.update(c, u);
    EXPECT_EQ(u.size(), n - failed);
    for (double w : {-2.5, 0.3, 1.9}) {
      const Eigen::VectorXd mu2 = mu + c * w;
      const Eigen::MatrixXd sigma2 = sigma - c * c.transpose();
      for (int i = 0; i < u.size(); ++i) {
        const int k = u.factor[static_cast<size_t>(i)];
        ASSERT_FALSE(ep.sites[k].failed);
        const double expected = acq::frozen_log_z(ep.sites[k], mu2, sigma2);
        EXPECT_NEAR(u.log_z_at(i, w), expected, 1e-8 * std::max(1.0, std::abs(expected)))
            << "scale " << scale << " k " << k << " w " << w;
      }
    }
  }
}

TEST(GaussHermite, MomentsOfTheStandardNormal) {
  const acq::Quadrature q = acq::gauss_hermite(16);
  double m0 = 0, m1 = 0, m2 = 0, m4 = 0, m6 = 0;
  for (size_t i = 0; i < q.nodes.size(); ++i) {
    const double x = q.nodes[i], w = q.weights[i];
    m0 += w;
    m1 += w * x;
    m2 += w * x * x;
    m4 += w * std::pow(x, 4);
    m6 += w * std::pow(x, 6);
  }
  EXPECT_NEAR(m0, 1.0, 1e-12);
  EXPECT_NEAR(m1, 0.0, 1e-12);
  EXPECT_NEAR(m2, 1.0, 1e-10);
  EXPECT_NEAR(m4, 3.0, 1e-9);
  EXPECT_NEAR(m6, 15.0, 1e-8);
}

namespace {
// I = H[Σ_j ω_j p_j] - Σ_j ω_j H[p_j] for p_j = exp(log p at node j).
double mutual_information(const std::vector<Eigen::VectorXd> &log_p, const acq::Quadrature &q) {
  Eigen::VectorXd mix = Eigen::VectorXd::Zero(log_p[0].size());
  double mean_h = 0.0;
  for (size_t j = 0; j < log_p.size(); ++j) {
    const Eigen::VectorXd p = log_p[j].array().exp();
    double h = 0.0;
    for (int k = 0; k < p.size(); ++k)
      if (std::isfinite(log_p[j][k])) h -= p[k] * log_p[j][k];  // (Eigen's exp clamps -inf)
    mean_h += q.weights[j] * h;
    mix += q.weights[j] * p;
  }
  double h_mix = 0.0;
  for (int k = 0; k < mix.size(); ++k)
    if (mix[k] > 0) h_mix -= mix[k] * std::log(mix[k]);
  return h_mix - mean_h;
}
}  // namespace

// Entropy search's frozen-site p_min after an observation against EP rerun
// from scratch at every innovation: the information gains agree.
TEST(FrozenPmin, InformationGainMatchesRerunningEp) {
  const acq::Quadrature q = acq::gauss_hermite(16);
  for (uint64_t seed : {5u, 6u, 7u}) {
    const int n = 10;
    Eigen::VectorXd mu;
    Eigen::MatrixXd sigma;
    random_case(n, seed, mu, sigma);
    const acq::PminResult ep = acq::ep_pmin(mu, sigma);
    const acq::FrozenPmin frozen(ep, mu, sigma);
    std::mt19937_64 rng(seed);
    Eigen::VectorXd a(n);
    for (int i = 0; i < n; ++i) a[i] = gaussian(rng);
    for (double noise : {0.05, 1.0}) {
      const Eigen::VectorXd c = sigma * a / std::sqrt(a.dot(sigma * a) + noise);
      acq::FrozenPmin::Update u;
      frozen.update(c, u);
      std::vector<Eigen::VectorXd> fast, rerun;
      for (double w : q.nodes) {
        Eigen::VectorXd lp(u.size());  // the failed factors' p_min is 0: left out
        for (int i = 0; i < u.size(); ++i) lp[i] = u.log_z_at(i, w);
        acq::normalise_log(lp);
        fast.push_back(lp);
        rerun.push_back(acq::ep_pmin(mu + c * w, sigma - c * c.transpose()).log_p);
      }
      const double i_fast = mutual_information(fast, q), i_rerun = mutual_information(rerun, q);
      std::printf("seed %d noise %.2f: frozen %.4f rerun %.4f\n", int(seed), noise, i_fast, i_rerun);
      EXPECT_NEAR(i_fast, i_rerun, 0.05 * i_rerun + 1e-3);  // the frozen sites run ~4 % high
    }
  }
}

// The vectorised innovation grid against the point-by-point sum (each node's
// log Z_k normalised by normalise_log, a failed factor at -inf): equal to
// rounding, on frozen updates of real EP results and on hand-made
// coefficients with failed factors, down to all of them failed (p uniform
// at every node, so no information).
TEST(FrozenPmin, VectorisedInnovationGridMatchesPointByPoint) {
  const acq::Quadrature q = acq::gauss_hermite(16);
  acq::InnovationInformation information(q);
  auto reference = [&](const acq::FrozenPmin::Update &u) {
    std::vector<Eigen::VectorXd> log_p;
    for (double w : q.nodes) {
      Eigen::VectorXd lp(u.log_z.size());
      for (int k = 0; k < lp.size(); ++k)
        lp[k] = u.log_z_at(k, w);
      acq::normalise_log(lp);
      log_p.push_back(lp);
    }
    return mutual_information(log_p, q);
  };
  int checked = 0;
  for (uint64_t seed : {5u, 6u, 7u}) {
    const int n = 12;
    Eigen::VectorXd mu;
    Eigen::MatrixXd sigma;
    random_case(n, seed, mu, sigma);
    const acq::FrozenPmin frozen(acq::ep_pmin(mu, sigma), mu, sigma);
    for (double noise : {0.01, 1.0}) {
      const Eigen::Index j = static_cast<Eigen::Index>(seed) % n;  // observe representer j
      const Eigen::VectorXd c = sigma.col(j) / std::sqrt(sigma(j, j) + noise);
      acq::FrozenPmin::Update u;
      frozen.update(c, u);
      const double expected = reference(u);
      ASSERT_GT(expected, 1e-3);
      EXPECT_NEAR(information(u), expected, 1e-12 * expected) << "seed " << seed << " noise " << noise;
      ++checked;
    }
  }
  std::mt19937_64 rng(11);
  for (int failed : {0, 3, 9, 10}) {
    acq::FrozenPmin::Update u;
    u.log_z.resize(10);
    u.h_c.resize(10);
    u.q.resize(10);
    u.s.resize(10);
    u.delta.resize(10);
    for (int k = 0; k < 10; ++k) {
      const bool dead = k < failed;  // as FrozenPmin::update leaves a failed factor
      const double s = dead ? 0.0 : 0.9 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
      u.log_z[k] = dead ? -std::numeric_limits<double>::infinity() : -5.0 * std::abs(gaussian(rng));
      u.h_c[k] = dead ? 0.0 : gaussian(rng);
      u.q[k] = dead ? 0.0 : gaussian(rng);
      u.s[k] = s;
      u.delta[k] = 1.0 - s;
    }
    const double expected = reference(u);
    if (failed == 10) EXPECT_NEAR(expected, 0.0, 1e-15);
    EXPECT_NEAR(information(u), expected, 1e-12 * std::max(expected, 1.0)) << failed << " failed";
    ++checked;
  }
  EXPECT_EQ(checked, 10);
}

// The innovation rule against an independent dense one: the information of
// one observation is an expectation over the innovation w ~ N(0, 1), which
// entropy search takes by an n-node Gauss-Hermite rule (config
// "innovations", 16 by default). The reference is the point-by-point sum
// over a trapezoid rule of 4,801 nodes on [-12, 12] (spacing 0.005, halved:
// the same to 1e-9). The joint is GP-like in 3-D with little independent
// variance (1e-4), N = 40, and the observed points lie between the
// representers with noise 0.1 % to 10 % of the prior variance, so that an
// observation can pin some representers down and p_min moves sharply with
// w. At every output scale 1e-6 ... 1e6 (measured: 16 nodes 3.6e-5
// relative at worst, 10 nodes 8.4e-4, 4 nodes 3.3e-2): the default rule is
// within 0.1 % of the reference, the 10-node rule (the faster setting
// measured in README, with 30 representers) within 1 %, and 4 nodes are not.
TEST(InnovationInformation, GaussHermiteAgainstADenseRuleAtEveryScale) {
  auto trapezoid = [](double h) {
    acq::Quadrature q;
    const int half = static_cast<int>(std::lround(12.0 / h));
    double total = 0.0;
    for (int i = -half; i <= half; ++i) {
      q.nodes.push_back(h * i);
      q.weights.push_back(std::exp(-0.5 * h * i * h * i));
      total += q.weights.back();
    }
    for (double &v : q.weights) v /= total;
    return q;
  };
  const acq::Quadrature dense = trapezoid(0.005), denser = trapezoid(0.0025);
  auto reference = [](const acq::FrozenPmin::Update &u, const acq::Quadrature &q) {
    std::vector<Eigen::VectorXd> log_p;
    for (double w : q.nodes) {
      Eigen::VectorXd lp(u.size());
      for (int k = 0; k < u.size(); ++k) lp[k] = u.log_z_at(k, w);
      acq::normalise_log(lp);
      log_p.push_back(lp);
    }
    return mutual_information(log_p, q);
  };
  acq::InnovationInformation rule16(acq::gauss_hermite(16)), rule10(acq::gauss_hermite(10)),
      rule4(acq::gauss_hermite(4));
  const int n = 40, dim = 3;
  std::mt19937_64 rng(1818);
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  Eigen::MatrixXd at(n, dim);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < dim; ++j) at(i, j) = uniform();
  const double ell = 0.3;
  auto kernel = [&](const Eigen::RowVectorXd &a, const Eigen::RowVectorXd &b) {
    return std::exp(-0.5 * (a - b).squaredNorm() / (ell * ell));
  };
  Eigen::MatrixXd sigma0(n, n);
  Eigen::VectorXd mu0(n);
  for (int i = 0; i < n; ++i) {
    mu0[i] = 0.5 * gaussian(rng);
    for (int j = 0; j < n; ++j) sigma0(i, j) = kernel(at.row(i), at.row(j));
  }
  sigma0.diagonal().array() += 1e-4;
  std::vector<Eigen::RowVectorXd> points;
  for (int p = 0; p < 4; ++p) {
    Eigen::RowVectorXd x(dim);
    for (int j = 0; j < dim; ++j) x[j] = uniform();
    points.push_back(x);
  }
  double worst16 = 0.0, worst10 = 0.0, worst4 = 0.0, worst_reference = 0.0;
  int checked = 0;
  for (double scale : {1e-6, 1e-3, 1.0, 1e3, 1e6}) {
    const Eigen::VectorXd mu = mu0 * scale;
    const Eigen::MatrixXd sigma = sigma0 * (scale * scale);
    const acq::FrozenPmin frozen(acq::ep_pmin(mu, sigma), mu, sigma);
    for (const Eigen::RowVectorXd &x : points) {
      Eigen::VectorXd k(n);
      for (int i = 0; i < n; ++i) k[i] = kernel(at.row(i), x) * scale * scale;
      for (double noise : {1e-3, 1e-2, 0.1}) {
        // [Sigma, k; k', (1 + noise) scale²] is a valid joint, so Sigma - cc' stays PSD.
        const Eigen::VectorXd c = k / (scale * std::sqrt(1.0 + noise));
        acq::FrozenPmin::Update u;
        frozen.update(c, u);
        const double expected = reference(u, dense);
        ASSERT_GT(expected, 1e-3) << "scale " << scale << " noise " << noise;
        if (scale == 1.0) worst_reference = std::max(worst_reference, std::abs(reference(u, denser) - expected) / expected);
        const double e16 = std::abs(rule16(u) - expected) / expected, e10 = std::abs(rule10(u) - expected) / expected;
        EXPECT_LT(e16, 1e-3) << "scale " << scale << " noise " << noise;
        EXPECT_LT(e10, 1e-2) << "scale " << scale << " noise " << noise;
        worst16 = std::max(worst16, e16);
        worst10 = std::max(worst10, e10);
        worst4 = std::max(worst4, std::abs(rule4(u) - expected) / expected);
        ++checked;
      }
    }
  }
  std::printf("largest relative error: 16 nodes %.2e, 10 nodes %.2e, 4 nodes %.2e; reference %.1e\n", worst16, worst10,
              worst4, worst_reference);
  EXPECT_LT(worst_reference, 1e-9);
  EXPECT_GT(worst4, 1e-2);  // the test tells a coarse rule from a good one
  EXPECT_EQ(checked, 60);
}
