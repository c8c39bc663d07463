// The exploration share's level rule (config explore_doubt, exploration.hpp,
// level_evidence.hpp): a lower level whose failures the top level refutes
// is no longer probed for the share; one whose failures it confirms keeps
// being. The chance that a level's failures are more often wrong than
// right, P(p < 1/2) under p ~ Beta(1 + confirmed, 1 + refuted), against a
// numerical integral of the Beta density; then on hand-made models: two
// failures of the cheap level refuted (P = 7/8) before the first top-level
// failure, and the share unspent, leave no probe worth anything and the
// top level its coverage value; the same two confirmed (P = 1/8) and one
// refuted (3/4, below the default 0.8) leave the probe its exploring value,
// as does explore_doubt 1 (the rule off) with two refuted. The evidence
// gate's weights (config evidence_trust): a top-level run beside a failure
// of a level refuted twice is worth f + (1 - f) / 2 of its value without
// them (weight 1/2, f the gate's floor), beside one of a level confirmed
// twice the same bit for bit.
#include "fixture.hpp"
#include "hand_made_model.hpp"
#include "level_evidence.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace mfal::acquisition::test;
namespace fs = mfal::plugins::failure_search;

namespace {

// P(p < 1/2) for p ~ Beta(1 + c, 1 + r): Simpson's rule on the density.
double beta_lower_half(int c, int r) {
  const int n = 20000;
  auto density = [&](double p) { return std::pow(p, c) * std::pow(1.0 - p, r); };
  auto simpson = [&](double a, double b) {
    const double h = (b - a) / n;
    double s = density(a) + density(b);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * density(a + i * h);
    return s * h / 3.0;
  };
  return simpson(0.0, 0.5) / simpson(0.0, 1.0);
}

double explore_rule_value(HandMadeModel &model, double x, uint32_t level, const nlohmann::json &config) {
  mfal::plugin::AcquisitionInstance acq = bundled().create_acquisition("failure-search", config);
  acq.prepare(*model.api(), 1);
  return acq.evaluate(&x, 1, level, nullptr);
}

// A found region [0.1, 0.3] (a top-level failure at 0.2, confirmed) and an
// unfound one [0.6, 0.8]; costs 1 and 10. The cheap level failed
// at 0.35 and 0.45 and the top level answered there with `top_answers`
// (negative: confirmed), before the top level's failure at 0.2.
HandMadeModel answered(std::vector<double> top_answers) {
  auto belief = [](double x) {
    if (x >= 0.1 && x <= 0.3) return Belief{-2.0, 1.0};
    if (x >= 0.6 && x <= 0.8) return Belief{-0.5, 1.0};
    return Belief{2.0, 1.0};
  };
  HandMadeModel m;
  m.belief = {belief, belief};
  m.cov_with_top = {[](double) { return 0.9; }, [](double) { return 1.0; }};
  m.costs = {1.0, 10.0};
  m.noise = {0.0, 0.0};
  const double at[] = {0.35, 0.45};
  for (size_t i = 0; i < top_answers.size(); ++i) {
    m.observations.push_back({at[i], 0, -0.3});
    m.observations.push_back({at[i], 1, top_answers[i]});
  }
  m.observations.push_back({0.2, 1, -0.5});
  m.observations.push_back({0.9, 1, 1.0});  // a harvesting run: the share pays for 2.5 probes
  m.confirmed = {0.2};
  for (size_t i = 0; i < top_answers.size(); ++i)
    if (top_answers[i] < 0.0) m.confirmed.push_back(at[i]);
  return m;
}

}  // namespace

TEST(FailureSearchExploreDoubt, ChanceMisleadingIsTheBetaTail) {
  for (int c = 0; c <= 6; ++c)
    for (int r = 0; r <= 6; ++r)
      EXPECT_NEAR(fs::chance_misleading({c, r}), beta_lower_half(c, r), 1e-9) << c << " " << r;
  EXPECT_DOUBLE_EQ(fs::chance_misleading({0, 0}), 0.5);
  EXPECT_DOUBLE_EQ(fs::chance_misleading({0, 2}), 7.0 / 8.0);
  EXPECT_DOUBLE_EQ(fs::chance_misleading({2, 0}), 1.0 / 8.0);
  EXPECT_NEAR(fs::chance_misleading({40, 60}), beta_lower_half(40, 60), 1e-6);  // deep in the tail
}

TEST(FailureSearchExploreDoubt, ARefutedLevelIsNoLongerProbedAConfirmedOneIs) {
  const nlohmann::json share = {{"penalty_radius", 0.01}, {"explore_share", 0.25}},
                       off = {{"penalty_radius", 0.01}, {"explore_share", 0.25}, {"explore_doubt", 1.0}},
                       harvest = {{"penalty_radius", 0.01}};
  for (double scale : {1e-3, 1.0, 1e3}) {
    HandMadeModel refuted = answered({0.4, 0.4}), confirmed = answered({-0.4, -0.4}), once = answered({0.4});
    for (HandMadeModel *m : {&refuted, &confirmed, &once}) m->scale = scale;
    // Refuted twice: no probe is worth anything, the top level harvests as without the share.
    for (double x : {0.28, 0.7}) {
      EXPECT_EQ(explore_rule_value(refuted, x, 0, share), 0.0) << x << " " << scale;
      EXPECT_EQ(explore_rule_value(refuted, x, 1, share), explore_rule_value(refuted, x, 1, harvest)) << x;
      EXPECT_GT(explore_rule_value(refuted, x, 1, share), 0.0) << x;
    }
    // Without the rule the same level explores: the probe leads and the top level is worth 0.
    EXPECT_GT(explore_rule_value(refuted, 0.7, 0, off), 0.0) << scale;
    EXPECT_EQ(explore_rule_value(refuted, 0.28, 1, off), 0.0) << scale;
    // Confirmed twice, or refuted once: the level explores as without the rule, bit for bit.
    for (HandMadeModel *m : {&confirmed, &once}) {
      EXPECT_GT(explore_rule_value(*m, 0.7, 0, share), 0.0) << scale;
      EXPECT_EQ(explore_rule_value(*m, 0.7, 0, share), explore_rule_value(*m, 0.7, 0, off)) << scale;
      EXPECT_EQ(explore_rule_value(*m, 0.28, 1, share), 0.0) << scale;
    }
  }
  // The rule stops a level once the chance reaches the doubt: one refutation (3/4) at doubt 3/4.
  const nlohmann::json at_once = {{"penalty_radius", 0.01}, {"explore_share", 0.25}, {"explore_doubt", 0.75}};
  HandMadeModel once = answered({0.4});
  EXPECT_EQ(explore_rule_value(once, 0.7, 0, at_once), 0.0);
  EXPECT_GT(explore_rule_value(once, 0.7, 1, at_once), 0.0);
  EXPECT_THROW(bundled().create_acquisition("failure-search", {{"explore_doubt", 0.4}}), std::exception);
  // 1/2 is the chance with no evidence: a doubt there would stop every level at once.
  EXPECT_THROW(bundled().create_acquisition("failure-search", {{"explore_doubt", 0.5}}), std::exception);
}

// Two levels, costs 1 and 5, the gate on (radius 1, floor 0.05): the cheap
// level failed at 0.35 and 0.45, the top level answered there with
// `top_answer`, and the cheap level failed at 0.9, unanswered.
TEST(FailureSearchEvidenceTrust, ARefutedLevelsFailuresWeighLessOnTheGate) {
  auto model = [](double top_answer, double scale) {
    HandMadeModel m;
    m.belief = {[](double) { return Belief{-0.2, 1.0}; }, [](double) { return Belief{0.3, 1.0}; }};
    m.cov_with_top = {[](double) { return 0.5; }, [](double) { return 1.0; }};
    m.costs = {1.0, 5.0};
    m.noise = {0.0, 0.0};
    m.observations = {{0.35, 0, -0.3}, {0.35, 1, top_answer}, {0.45, 0, -0.3}, {0.45, 1, top_answer}, {0.9, 0, -0.1}};
    if (top_answer < 0.0) m.confirmed = {0.35, 0.45};
    m.scale = scale;
    return m;
  };
  const nlohmann::json weighed = {{"evidence_trust", true}}, plain = {{"evidence_trust", false}};
  for (double scale : {1e-3, 1.0, 1e3}) {
    HandMadeModel refuted = model(0.4, scale), confirmed = model(-0.4, scale);
    const double without = explore_rule_value(refuted, 0.9, 1, plain);
    EXPECT_GT(without, 0.0) << scale;
    EXPECT_NEAR(explore_rule_value(refuted, 0.9, 1, weighed) / without, 0.05 + 0.95 * 0.5, 1e-12) << scale;
    EXPECT_EQ(explore_rule_value(confirmed, 0.9, 1, weighed), explore_rule_value(confirmed, 0.9, 1, plain)) << scale;
    // The probe of the cheap level is not gated: the same with and without the weights.
    EXPECT_EQ(explore_rule_value(refuted, 0.6, 0, weighed), explore_rule_value(refuted, 0.6, 0, plain)) << scale;
  }
  EXPECT_DOUBLE_EQ(fs::failure_evidence_weight({0, 2}), 0.5);
  EXPECT_DOUBLE_EQ(fs::failure_evidence_weight({0, 1}), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(fs::failure_evidence_weight({3, 3}), 1.0);
  EXPECT_DOUBLE_EQ(fs::failure_evidence_weight({0, 0}), 1.0);
}
