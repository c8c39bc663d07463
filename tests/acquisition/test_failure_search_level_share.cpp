// Failure search's share cap (config trust_share, level_share.hpp) through
// the real plugin on hand-made AR1 models: a cheap level sin(6 pi x) / 2
// seen at twelve points (cost 1 each), failing on (1/6, 1/3), (1/2, 2/3)
// and (5/6, 1), and three top-level runs at its failures, all refuted or all
// confirmed. The cap is s0 + (1 - s0) k with k = max(0, 2 t - 1), t = (a + 1)
// / (n + 2) for a agreeing of n decisive pairs; a probe is worth something
// only while the level's share of the spend, that probe included, is
// within it.
#include "fixture.hpp"

#include "level_share.hpp"

#include <gtest/gtest.h>

namespace mfal::acquisition::test {
namespace {

using mfal::plugin::AcquisitionInstance;

struct SharedLevel {
  std::shared_ptr<mfal::model::MultiFidelityGp> gp = std::make_shared<mfal::model::MultiFidelityGp>(1, 2);
  std::unique_ptr<mfal::model::HostModel> host;
  // The top-level runs at the cheap failures 3.5/12, 6.5/12 and 10.5/12 have robustness `top_y`
  // each (of the sign that refutes or confirms), the top level costs `top_cost`.
  SharedLevel(const std::vector<double> &top_y, double top_cost) {
    const std::vector<double> top_x = {3.5 / 12.0, 6.5 / 12.0, 10.5 / 12.0};  // at cheap points
    mfal::model::RowMatrix x(static_cast<long>(12 + top_y.size()), 1);
    std::vector<uint32_t> lv;
    Eigen::VectorXd y(x.rows());
    for (long i = 0; i < x.rows(); ++i) {
      const bool at_top = i >= 12;
      x(i, 0) = at_top ? top_x[static_cast<size_t>(i - 12)] : (i + 0.5) / 12.0;
      lv.push_back(at_top ? 1 : 0);
      y[i] = at_top ? top_y[static_cast<size_t>(i - 12)] : 0.5 * std::sin(6.0 * M_PI * x(i, 0));
    }
    gp->set_data(x, lv, y);
    mfal::model::Ar1Hyperparameters h(mfal::model::KernelType::Rbf, 1, 2);
    h.kernels[0].set_variance(1.0);
    h.kernels[1].set_variance(0.1);
    for (auto &k : h.kernels) k.set_lengthscales(Eigen::VectorXd::Constant(1, 0.1));
    h.noise = {1e-8, 1e-8};
    h.eta[1] = 1.0;
    gp->set_hyperparameters(h);
    host = std::make_unique<mfal::model::HostModel>(gp, std::vector<double>{1.0, top_cost}, std::vector<double>{0.0},
                                                    std::vector<double>{1.0});
  }
  // The cheap level's value on a grid of 21 points with trust_share s0.
  std::vector<double> probes(double s0) const {
    AcquisitionInstance acq = bundled().create_acquisition("failure-search", {{"trust_share", s0}});
    acq.prepare(*host->api(), 1);
    std::vector<double> v;
    for (int i = 0; i <= 20; ++i) {
      const double x = i / 20.0;
      v.push_back(acq.evaluate(&x, 1, 0, nullptr));
    }
    return v;
  }
};

bool all_zero(const std::vector<double> &v) {
  return std::all_of(v.begin(), v.end(), [](double a) { return a == 0.0; });
}

const std::vector<double> kRefuted = {0.3, 0.4, 0.2}, kConfirmed = {-0.3, -0.4, -0.2};

// Refuted at every top-level run: 0 of 3, the cap is s0. Spent: 12 of 27
// (top cost 5), 13 / 28 = 0.464 with the next probe.
TEST(FailureSearchLevelShare, ALevelRefutedEverywhereGetsAtMostItsCappedShare) {
  const SharedLevel level(kRefuted, 5.0);
  const std::vector<double> free = level.probes(0.0);
  EXPECT_FALSE(all_zero(free));
  EXPECT_TRUE(all_zero(level.probes(0.3)));
  EXPECT_TRUE(all_zero(level.probes(0.46)));
  EXPECT_EQ(level.probes(0.47), free);  // within the cap the value is the rule-free one, bit for bit
  EXPECT_DOUBLE_EQ(mfal::plugins::failure_search::share_cap(0.3, {0, 3}), 0.3);
}

// Confirmed at every top-level run: 3 of 3, t = 4/5, cap = s0 + 0.6 (1 - s0),
// above the 0.464 the next probe takes for every s0.
TEST(FailureSearchLevelShare, ALevelConfirmedEverywhereIsProbedFreely) {
  const SharedLevel level(kConfirmed, 5.0);
  const std::vector<double> free = level.probes(0.0);
  EXPECT_FALSE(all_zero(free));
  for (double s0 : {0.01, 0.1, 0.3}) EXPECT_EQ(level.probes(s0), free) << s0;
  // One refuted of the three: t = 3/5, cap = s0 + 0.2 (1 - s0): 0.28 for s0 = 0.1, below 0.464.
  EXPECT_TRUE(all_zero(SharedLevel({-0.3, 0.4, -0.2}, 5.0).probes(0.1)));
}

// An untrusted level is still probed at s0: with the top level at cost 50
// the twelve probes are 12 of 162, the next 13 / 163 = 0.080 <= 0.1; at cost
// 30, 13 / 103 = 0.126 > 0.1.
TEST(FailureSearchLevelShare, AnUntrustedLevelIsStillProbedAtTheRareRate) {
  const SharedLevel cheap_enough(kRefuted, 50.0), not_yet(kRefuted, 30.0);
  EXPECT_FALSE(all_zero(cheap_enough.probes(0.1)));
  EXPECT_EQ(cheap_enough.probes(0.1), cheap_enough.probes(0.0));
  EXPECT_TRUE(all_zero(not_yet.probes(0.1)));
  EXPECT_FALSE(all_zero(not_yet.probes(0.0)));
}

}  // namespace
}  // namespace mfal::acquisition::test
