// Failure search's share cap (config trust_share, level_share.hpp) through
// the real plugin on hand-made AR1 models: the sine level of
// sine_level.hpp (twelve points at cost 1) and three top-level runs at its
// failures, refuted or confirmed. The cap is s0 + (1 - s0) k with k = max(0, 2 t - 1), t = (a + 1)
// / (n + 2) for a agreeing of n decisive pairs; a probe is worth something
// only while the level's share of the spend, that probe included, is
// within it.
#include "sine_level.hpp"

#include "level_share.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace mfal::acquisition::test {
namespace {

// The sine level (sine_level.hpp) with top-level runs at three of its
// failing points, 3.5/12, 6.5/12 and 10.5/12, of robustness `top_y` (of the
// sign that refutes or confirms), the top level at cost `top_cost`.
// `at` moves the three runs elsewhere (e.g. to safe cheap points).
struct SharedLevel : SineLevel {
  SharedLevel(const std::vector<double> &top_y, double top_cost,
              const std::vector<double> &at = {3.5 / 12.0, 6.5 / 12.0, 10.5 / 12.0})
      : SineLevel({{at[0], top_y[0]}, {at[1], top_y[1]}, {at[2], top_y[2]}}, 1.0, top_cost) {}
  // The cheap level's value on a grid of 21 points with trust_share s0.
  std::vector<double> probes(double s0) const {
    std::vector<double> v;
    for (int i = 0; i <= 20; ++i) v.push_back(value(i / 20.0, 0, {{"trust_share", s0}}));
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
  // One refuted of the three: t = 3/5, cap = s0 + 0.2 (1 - s0): 0.28 for s0 = 0.1, below 0.464; 0.48 for
  // s0 = 0.35, above it, where 0 of 3 (cap 0.35) would block.
  const SharedLevel one_refuted({-0.3, 0.4, -0.2}, 5.0);
  EXPECT_TRUE(all_zero(one_refuted.probes(0.1)));
  EXPECT_EQ(one_refuted.probes(0.35), one_refuted.probes(0.0));
}

// Top-level runs where both levels are safe (0.5/12, 4.5/12, 8.5/12) decide
// nothing: no decisive pair, the cap stays s0 (were they counted as agreeing,
// 3 of 3 would lift it to s0 + 0.6 (1 - s0) and free the probes at 0.3).
TEST(FailureSearchLevelShare, PairsSafeOnBothLevelsAreNoEvidence) {
  const SharedLevel level({0.3, 0.4, 0.2}, 5.0, {0.5 / 12.0, 4.5 / 12.0, 8.5 / 12.0});
  EXPECT_FALSE(all_zero(level.probes(0.0)));
  EXPECT_TRUE(all_zero(level.probes(0.3)));
  EXPECT_EQ(level.probes(0.47), level.probes(0.0));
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
