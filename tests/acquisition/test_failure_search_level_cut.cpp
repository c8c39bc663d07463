// Failure search with a level the model cuts (model/level_cut.hpp,
// level_trust.hpp), through the real plugin on the AR1 GP. A cheap level
// failing on (1/6, 1/3), (1/2, 2/3) and (5/6, 1) whose counterexamples the
// top level refutes: after one refuted counterexample the rule keeps it and
// it is still probed; after two (kCutMargin) the rule cuts it, the model's
// scale from it is 0, and it is worth nothing anywhere while the top
// level's value is the ungated one (with every lower level cut the search
// is the top level's alone). The hyperparameters are set by hand (a fit to
// two or three top-level points is too sure of itself to leave anything to
// probe: sine_level.hpp); the rule's own fits decide the cut. The calibrated rule
// (model.level_cut "calibrated") cuts the same level one refuted
// counterexample later.
#include "sine_level.hpp"

#include "model/level_cut.hpp"

#include <gtest/gtest.h>

namespace mfal::acquisition::test {
namespace {

// The sine level with the top-level runs (x, y) and eta = `eta`; cut():
// which levels the rule cuts from its held-out predictions.
struct Model : SineLevel {
  Model(const std::vector<std::pair<double, double>> &top, double eta) : SineLevel(top, eta) {}
  std::vector<bool> cut(mfal::model::LevelCut rule = mfal::model::LevelCut::sign) const {
    mfal::model::FitOptions o;
    o.seed = 3;
    return mfal::model::levels_to_cut(*gp, {}, Eigen::VectorXd::Ones(1), o, rule);
  }
};

const nlohmann::json kUngated = {{"evidence_radius", 0.0}};

TEST(FailureSearchLevelCut, LevelThatKeepsDisagreeingStopsBeingProbed) {
  const std::vector<std::pair<double, double>> one = {{0.0417, 0.2}, {0.25, 0.3}};  // one refuted
  const Model kept(one, 1.0);
  EXPECT_TRUE(kept.cut().empty());
  double best_probe = 0.0;
  for (double x = 0.0; x <= 1.0; x += 0.05) best_probe = std::max(best_probe, kept.value(x, 0));
  EXPECT_GT(best_probe, 0.0);
  EXPECT_NE(kept.value(0.95, 1), kept.value(0.95, 1, kUngated));  // gated by the cheap failures

  std::vector<std::pair<double, double>> two = one;
  two.push_back({0.5417, 0.4});  // a second refuted one
  EXPECT_EQ(Model(two, 1.0).cut(), (std::vector<bool>{false, true}));
  // A third refuted and one confirmed (0.875: both fail): 3 - 1, cut too.
  std::vector<std::pair<double, double>> more = two;
  more.push_back({0.2917, 0.3});
  more.push_back({0.875, -0.2});
  EXPECT_EQ(Model(more, 1.0).cut(), (std::vector<bool>{false, true}));
  for (const auto &data : {two, more}) {
    const Model cut(data, 0.0);  // what the cut fit fixes
    for (double x = 0.0; x <= 1.0; x += 0.05) {
      EXPECT_EQ(cut.value(x, 0), 0.0) << x;
      EXPECT_EQ(cut.value(x, 1), cut.value(x, 1, kUngated)) << x;  // no gate: the cheap failures are no evidence
    }
  }
  // Near the confirmed failure the top level is likely to fail (P >= 1/2),
  // where even an uninformative probe would be worth P / (c_l + c_T) > 0.
  const Model cut(more, 0.0);
  EXPECT_GT(cut.value(0.95, 1), 0.0);
  double m, v;
  const double x = 0.95;
  cut.gp->predict(&x, 1, m, v, nullptr, nullptr);
  EXPECT_LT(m, 0.0);
  // The same data with the level kept (eta 1): probed, so it is the cut that stops it.
  EXPECT_GT(Model(two, 1.0).value(0.9, 0), 0.0);
}

}  // namespace
}  // namespace mfal::acquisition::test

namespace mfal::acquisition::test {
namespace {

// The calibrated rule on the same level: two refuted counterexamples and a
// safe run are not yet enough (a Bayes factor of 2.8 against the level),
// a third is, and the level is then worth nothing to failure search.
TEST(FailureSearchLevelCut, CalibratedRuleCutsOnTheThirdRefutedCounterexample) {
  using mfal::model::LevelCut;
  std::vector<std::pair<double, double>> data = {{0.0417, 0.2}, {0.25, 0.3}, {0.5417, 0.4}};
  EXPECT_TRUE(Model(data, 1.0).cut(LevelCut::calibrated).empty());
  data.push_back({0.2917, 0.3});
  EXPECT_EQ(Model(data, 1.0).cut(LevelCut::calibrated), (std::vector<bool>{false, true}));
  const Model cut(data, 0.0);
  for (double x = 0.0; x <= 1.0; x += 0.05) EXPECT_EQ(cut.value(x, 0), 0.0) << x;
}

}  // namespace
}  // namespace mfal::acquisition::test

namespace mfal::acquisition::test {
namespace {

// With phase "auto" a failure ends the search phase only on a level that is
// not cut: the cut level's failing probes (0.3 and 0.9 fail on it) leave the
// values the pinned search phase gives, the same data on a kept level those
// of the coverage phase.
TEST(FailureSearchLevelCut, ACutLevelsFailuresLeaveTheSearchPhaseOn) {
  const std::vector<std::pair<double, double>> refuted = {{0.0417, 0.2}, {0.25, 0.3}, {0.5417, 0.4}};
  const nlohmann::json automatic = {{"phase", "auto"}}, search = {{"phase", "search"}},
                       coverage = {{"phase", "coverage"}};
  const Model cut(refuted, 0.0), kept(refuted, 1.0);
  int differ = 0;
  for (double x = 0.0; x <= 1.0; x += 0.05) {
    EXPECT_EQ(cut.value(x, 1, automatic), cut.value(x, 1, search)) << x;
    EXPECT_EQ(kept.value(x, 1, automatic), kept.value(x, 1, coverage)) << x;
    differ += cut.value(x, 1, search) != cut.value(x, 1, coverage);
  }
  EXPECT_GT(differ, 10);  // the two phases tell apart
}

}  // namespace
}  // namespace mfal::acquisition::test
