// The failure-search acquisition (plugins/acquisitions/failure-search): its
// lookahead against Monte Carlo, its value on hand-made models (the sign of
// rho at the threshold, confirmed neighbourhoods, a lower level that does
// not tell the top level's sign, the evidence gate), scale invariance, determinism, the
// confirmed set the host serves it (ABI 1.1), on a GP: the joint
// posterior's values and the batched evaluate (ABI 1.2), and the phase
// rule: before any failure the search value, after it the coverage value.
#include "fixture.hpp"
#include "hand_made_model.hpp"
#include "lookahead.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace mfal::acquisition::test;
using mfal::plugin::AcquisitionInstance;
namespace fs = mfal::plugins::failure_search;

namespace {

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

const nlohmann::json kUngated = {{"evidence_radius", 0.0}};

double value(HandMadeModel &model, double x, uint32_t level, const nlohmann::json &config = {}) {
  AcquisitionInstance acq = bundled().create_acquisition("failure-search", config);
  acq.prepare(*model.api(), 1);
  return acq.evaluate(&x, 1, level, nullptr);
}

// Top level only, the same belief everywhere.
HandMadeModel single_level(Belief b, double cost = 5.0) {
  HandMadeModel m;
  m.belief = {[b](double) { return b; }};
  m.cov_with_top = {[b](double) { return b.var; }};
  m.costs = {cost};
  m.noise = {0.0};
  return m;
}

// Two levels, a lower level of variance 1 and covariance `cov` with a top
// level N(mean, 1); costs 1 and 5.
HandMadeModel two_levels(double mean, double cov) {
  HandMadeModel m;
  m.belief = {[](double) { return Belief{0.0, 1.0}; }, [mean](double) { return Belief{mean, 1.0}; }};
  m.cov_with_top = {[cov](double) { return cov; }, [](double) { return 1.0; }};
  m.costs = {1.0, 5.0};
  m.noise = {0.0, 0.0};
  return m;
}

}  // namespace

// The lookahead's (reward, go) are expectations over the probe's outcome
// z ~ N(0, 1): brute force by Monte Carlo (1e6 draws, standard error below
// 5e-4) over sharp and vague probes and both thresholds.
TEST(FailureSearchLookahead, MatchesMonteCarlo) {
  struct Case {
    double mean, sd, beta, threshold;
  };
  std::mt19937_64 gen(5);
  std::normal_distribution<double> normal;
  for (const Case c : {Case{0.0, 1.0, 0.9, 0.5}, Case{0.8, 1.0, 0.99, 0.5}, Case{-0.3, 2.0, 0.5, 0.5},
                       Case{0.4, 1.0, 0.999, 0.8}, Case{1.5, 0.7, 0.3, 0.5}, Case{-1.0, 1.0, 0.95, 0.9}}) {
    const double sd_post = std::sqrt(c.sd * c.sd - c.beta * c.beta);
    double reward = 0.0, go = 0.0;
    const int n = 1000000;
    for (int i = 0; i < n; ++i) {
      const double p = normal_cdf(-(c.mean + c.beta * normal(gen)) / sd_post);
      if (p >= c.threshold) {
        reward += p / n;
        go += 1.0 / n;
      }
    }
    const fs::ProbeOutcome o =
        fs::probe_then_confirm(c.mean, c.sd, c.beta, c.threshold, fs::normal_quantile(c.threshold), 48);
    EXPECT_NEAR(o.reward, reward, 2e-3) << c.mean << " " << c.beta << " " << c.threshold;
    EXPECT_NEAR(o.go, go, 2e-3) << c.mean << " " << c.beta << " " << c.threshold;
  }
}

TEST(FailureSearchLookahead, LimitsOfThePerfectAndTheUselessProbe) {
  // A probe that decides the sign: every confirmation it sends is a failure.
  const fs::ProbeOutcome perfect = fs::probe_then_confirm(0.3, 1.0, 1.0, 0.5, 0.0, 48);
  EXPECT_NEAR(perfect.reward, normal_cdf(-0.3), 1e-15);
  EXPECT_NEAR(perfect.go, normal_cdf(-0.3), 1e-15);
  // A probe uncorrelated with the top level: confirm iff already likely.
  const fs::ProbeOutcome likely = fs::probe_then_confirm(-0.3, 1.0, 0.0, 0.5, 0.0, 48);
  EXPECT_EQ(likely.go, 1.0);
  EXPECT_NEAR(likely.reward, normal_cdf(0.3), 1e-15);
  const fs::ProbeOutcome unlikely = fs::probe_then_confirm(0.3, 1.0, 0.0, 0.5, 0.0, 48);
  EXPECT_EQ(unlikely.go, 0.0);
  EXPECT_EQ(unlikely.reward, 0.0);
}

TEST(FailureSearch, LoadsWithItsFlagsAndRejectsBadConfig) {
  EXPECT_EQ(bundled().create_acquisition("failure-search").flags(), static_cast<uint32_t>(MFAL_ACQ_COST_AWARE));
  for (const auto &bad : {nlohmann::json{{"confirm_threshold", 0.2}}, nlohmann::json{{"penalty_radius", -1}},
                          nlohmann::json{{"penalty_depth", 1.5}}, nlohmann::json{{"quadrature_intervals", 7}}, nlohmann::json{{"radius", 0.1}},
                          nlohmann::json{{"evidence_radius", -0.1}}, nlohmann::json{{"evidence_floor", 1.5}}})
    EXPECT_THROW(bundled().create_acquisition("failure-search", bad), std::exception) << bad.dump();
}

// A point at rho = 0 with a large variance is worth more than a point far
// on the safe side with a small one; the top-level value is P(rho < 0) / cost.
TEST(FailureSearch, UncertainThresholdBeatsConfidentSafety) {
  HandMadeModel m;
  m.belief = {[](double x) { return x < 0.5 ? Belief{0.0, 4.0} : Belief{3.0, 0.01}; }};
  m.cov_with_top = {[](double) { return 1.0; }};
  m.costs = {5.0};
  m.noise = {0.0};
  const double uncertain = value(m, 0.2, 0), confident = value(m, 0.8, 0);
  EXPECT_NEAR(uncertain, 0.5 / 5.0, 1e-15);
  EXPECT_NEAR(confident, normal_cdf(-30.0) / 5.0, 1e-200);
  EXPECT_GT(uncertain, 1e6 * confident);
}

// Near a confirmed counterexample a failure is no new failure mode: the
// value there drops by the penalty 1 - exp(-d^2 / 2 r^2).
TEST(FailureSearch, ConfirmedNeighbourhoodIsPenalised) {
  HandMadeModel m = single_level({-1.0, 1.0});
  const double free_value = value(m, 0.52, 0);
  EXPECT_NEAR(free_value, normal_cdf(1.0) / 5.0, 1e-15);
  EXPECT_NEAR(value(m, 0.9, 0), free_value, 1e-15);
  m.confirmed = {0.5};
  auto penalty = [](double d, double r) { return 1.0 - std::exp(-0.5 * d * d / (r * r)); };
  EXPECT_EQ(value(m, 0.5, 0), 0.0);
  EXPECT_NEAR(value(m, 0.52, 0), free_value * penalty(0.02, 0.2), 1e-15);  // the default radius
  EXPECT_NEAR(value(m, 0.9, 0), free_value * penalty(0.4, 0.2), 1e-15);
  EXPECT_LT(value(m, 0.52, 0), 0.05 * value(m, 0.9, 0));
  EXPECT_NEAR(value(m, 0.52, 0, {{"penalty_radius", 0.01}}), free_value * penalty(0.02, 0.01), 1e-15);
  // A 1.0 host serves no confirmed set: the failing top-level observations stand in.
  HandMadeModel old = single_level({-1.0, 1.0});
  old.serves_confirmed = false;
  old.confirmed = {0.1};  // not served, so not seen
  old.observations = {{0.5, 0, -0.2}, {0.3, 0, 0.4}};
  EXPECT_NEAR(value(old, 0.52, 0), free_value * penalty(0.02, 0.2), 1e-15);
  EXPECT_NEAR(value(old, 0.1, 0), free_value * penalty(0.4, 0.2), 1e-15);  // 0.3 is safe
}

// The region discount (region_discount.hpp): on a model that fails on
// [0.1, 0.3] and [0.6, 0.8] (mean -1, variance 1; +2 elsewhere), with a
// counterexample confirmed at 0.2, a candidate the model's failure set joins
// to it (0.28: the midpoint 0.24 fails) keeps 1 - k P(f(0.24) < 0) of its
// value; one a safe stretch separates from it (0.7: the midpoint 0.45 is
// safe) keeps nearly all of it, so the second region is preferred. Off (the
// default, or nothing confirmed): the value without it, bit for bit.
TEST(FailureSearch, RegionDiscountPrefersAFailureTheModelDoesNotConnect) {
  HandMadeModel m;
  m.belief = {[](double x) {
    const bool fails = (x >= 0.1 && x <= 0.3) || (x >= 0.6 && x <= 0.8);
    return fails ? Belief{-1.0, 1.0} : Belief{2.0, 1.0};
  }};
  m.cov_with_top = {[](double) { return 1.0; }};
  m.costs = {5.0};
  m.noise = {0.0};
  const nlohmann::json thin = {{"penalty_radius", 0.01}}, discount = {{"penalty_radius", 0.01}, {"region_discount", 0.8}};
  const double free_value = normal_cdf(1.0) / 5.0;
  EXPECT_NEAR(value(m, 0.28, 0, discount), free_value, 1e-15);  // nothing confirmed
  m.confirmed = {0.2};
  auto penalty = [](double d) { return 1.0 - std::exp(-0.5 * d * d / (0.01 * 0.01)); };
  EXPECT_EQ(value(m, 0.28, 0, thin), value(m, 0.28, 0, {{"penalty_radius", 0.01}, {"region_discount", 0.0}}));
  EXPECT_NEAR(value(m, 0.28, 0, thin), free_value * penalty(0.08), 1e-15);
  EXPECT_NEAR(value(m, 0.28, 0, discount), free_value * penalty(0.08) * (1.0 - 0.8 * normal_cdf(1.0)), 1e-15);
  EXPECT_NEAR(value(m, 0.7, 0, discount), free_value * penalty(0.5) * (1.0 - 0.8 * normal_cdf(-2.0)), 1e-15);
  EXPECT_GT(value(m, 0.7, 0, discount), 2.5 * value(m, 0.28, 0, discount));
  EXPECT_LT(value(m, 0.7, 0, thin), 1.0001 * value(m, 0.28, 0, thin));  // without it the two are level
  // The nearest confirmed point decides: with 0.75 confirmed too, 0.7 is joined to it.
  m.confirmed = {0.2, 0.75};
  EXPECT_NEAR(value(m, 0.7, 0, discount),
              free_value * penalty(0.5) * penalty(0.05) * (1.0 - 0.8 * normal_cdf(1.0)), 1e-15);
  EXPECT_THROW(bundled().create_acquisition("failure-search", {{"region_discount", 1.5}}), std::exception);
}

// penalty_depth w < 1 leaves a fraction 1 - w of the value at a confirmed
// point, and each further confirmed neighbour multiplies it again.
TEST(FailureSearch, PartialPenaltyDepth) {
  HandMadeModel m = single_level({-1.0, 1.0});
  const double free_value = value(m, 0.52, 0);
  m.confirmed = {0.5};
  const nlohmann::json half = {{"penalty_depth", 0.5}};
  auto penalty = [](double d, double w) { return 1.0 - w * std::exp(-0.5 * d * d / (0.2 * 0.2)); };
  EXPECT_NEAR(value(m, 0.5, 0, half), 0.5 * free_value, 1e-15);  // the same belief everywhere
  EXPECT_NEAR(value(m, 0.52, 0, half), free_value * penalty(0.02, 0.5), 1e-15);
  EXPECT_NEAR(value(m, 0.52, 0, {{"penalty_depth", 1.0}}), value(m, 0.52, 0), 0.0);  // the default
  EXPECT_EQ(value(m, 0.52, 0, {{"penalty_depth", 0.0}}), free_value);
  m.confirmed = {0.5, 0.54};
  EXPECT_NEAR(value(m, 0.52, 0, half), free_value * penalty(0.02, 0.5) * penalty(0.02, 0.5), 1e-15);
}

// A lower level that tells the top level's sign is worth more than going to
// the top directly (it costs 1, the top 5); one that does not (covariance
// 0.1 of 1) is worth less than the top level. (Without the evidence gate:
// these models have no observations.)
TEST(FailureSearch, LowerLevelThatDisagreesWithTheTopIsWorthLess) {
  HandMadeModel agrees = two_levels(0.5, 0.95), disagrees = two_levels(0.5, 0.1);
  const double top = value(agrees, 0.3, 1, kUngated);
  EXPECT_NEAR(top, normal_cdf(-0.5) / 5.0, 1e-15);
  EXPECT_EQ(value(disagrees, 0.3, 1, kUngated), top);
  EXPECT_GT(value(agrees, 0.3, 0, kUngated), 1.5 * top);
  EXPECT_LT(value(disagrees, 0.3, 0, kUngated), 1e-3 * top);
  // A likely counterexample (P = 0.93) is worth confirming on the top level
  // directly rather than probing first, even through the agreeing level.
  HandMadeModel likely = two_levels(-1.5, 0.95);
  EXPECT_GT(value(likely, 0.3, 1, kUngated), value(likely, 0.3, 0, kUngated));
}

// The probe cost floor: a lower level's cost counts as at least
// probe_cost_floor (1/30) times the top level's. At costs 1 and 100 the
// probe is valued at cost 100/30, checked against the lookahead by hand; at
// costs 1 and 5 (5/30 < 1) and with the floor 0 it keeps its own cost.
TEST(FailureSearch, ProbeCostFloorAtHighCostRatios) {
  HandMadeModel m = two_levels(0.5, 0.95);
  const fs::ProbeOutcome probe = fs::probe_then_confirm(0.5, 1.0, 0.95, 0.5, 0.0, 48);
  EXPECT_NEAR(value(m, 0.3, 0, kUngated), probe.reward / (1.0 + 5.0 * probe.go), 1e-15);
  m.costs = {1.0, 100.0};
  EXPECT_NEAR(value(m, 0.3, 0, kUngated), probe.reward / (100.0 / 30.0 + 100.0 * probe.go), 1e-15);
  const nlohmann::json off = {{"evidence_radius", 0.0}, {"probe_cost_floor", 0.0}};
  EXPECT_NEAR(value(m, 0.3, 0, off), probe.reward / (1.0 + 100.0 * probe.go), 1e-15);
  EXPECT_NEAR(value(m, 0.3, 0, {{"evidence_radius", 0.0}, {"probe_cost_floor", 0.1}}),
              probe.reward / (10.0 + 100.0 * probe.go), 1e-15);
  EXPECT_EQ(value(m, 0.3, 1, off), value(m, 0.3, 1, kUngated));  // the top level's value is its own
  EXPECT_THROW(bundled().create_acquisition("failure-search", {{"probe_cost_floor", 2.0}}), std::exception);
}

// The evidence gate (evidence_radius s, evidence_floor 0): a top-level run
// is worth P_T / c_T times exp(-d^2 / 2 s^2) (1-D box [0, 1]), d the
// distance to the nearest FAILING observation of any level; a safe
// observation is evidence only for the confirmation at its own point (the
// probe-then-confirm plan's; within the distinct tolerance, 0.01 here) if
// it is a lower level's; neither the lower level's value nor a one-level
// model (BO) is gated. Defaults s = 1, floor 0.05; s = 0 turns it off.
TEST(FailureSearch, EvidenceGateValuesTopRunsNearObservedFailuresOnly) {
  HandMadeModel m = two_levels(-0.5, 0.95);
  m.observations = {{0.2, 0, -0.1}, {0.8, 0, 0.4}, {0.6, 1, 0.3}};
  const nlohmann::json gate = {{"evidence_radius", 0.1}, {"evidence_floor", 0.0}};
  const double top = normal_cdf(0.5) / 5.0, low = value(m, 0.5, 0);
  EXPECT_NEAR(value(m, 0.5, 1, kUngated), top, 1e-15);
  EXPECT_NEAR(value(m, 0.5, 1), top * (0.05 + 0.95 * std::exp(-0.5 * 0.09)), 1e-15);  // the defaults
  EXPECT_NEAR(value(m, 0.2, 1, gate), top, 1e-15);  // at the failing cheap observation
  for (double x : {0.25, 0.5, 0.6, 0.6095, 0.82})  // 0.6 (top) and 0.8 (cheap) are safe: no evidence here
    EXPECT_NEAR(value(m, x, 1, gate), top * std::exp(-0.5 * (x - 0.2) * (x - 0.2) / 0.01), 1e-15) << x;
  EXPECT_LT(value(m, 0.82, 1, gate), 1e-7 * top);
  for (double x : {0.8, 0.809, 0.791})  // the confirmation of the cheap probe at 0.8
    EXPECT_NEAR(value(m, x, 1, gate), top, 1e-15) << x;
  EXPECT_EQ(value(m, 0.5, 0, gate), low);  // the probe-then-confirm plan is not gated
  EXPECT_EQ(value(m, 0.5, 0, kUngated), low);
  EXPECT_GT(value(m, 0.8, 0, gate), value(m, 0.8, 1, gate));  // so far from failures the cheap level goes first
  // A failing top-level observation is evidence too; before any failure there is none.
  m.observations.push_back({0.7, 1, -0.2});
  EXPECT_NEAR(value(m, 0.75, 1, gate), top * std::exp(-0.5 * 0.05 * 0.05 / 0.01), 1e-15);
  m.observations = {{0.8, 0, 0.4}};
  EXPECT_EQ(value(m, 0.5, 1, gate), 0.0);
  // evidence_floor f keeps a share of the value everywhere, so a campaign
  // whose cheap level never fails still runs the top level: f + (1 - f) e.
  const nlohmann::json floor = {{"evidence_radius", 0.1}, {"evidence_floor", 0.2}};
  EXPECT_NEAR(value(m, 0.5, 1, floor), 0.2 * top, 1e-15);
  m.observations = {{0.2, 0, -0.1}};
  EXPECT_NEAR(value(m, 0.5, 1, floor), top * (0.2 + 0.8 * std::exp(-0.5 * 0.09 / 0.01)), 1e-15);
  EXPECT_NEAR(value(m, 0.2, 1, floor), top, 1e-15);
  // One level (BO): no gate.
  HandMadeModel single = single_level({-0.5, 1.0});
  single.observations = {{0.9, 0, 0.3}};
  EXPECT_EQ(value(single, 0.1, 0, gate), value(single, 0.1, 0, kUngated));
  EXPECT_EQ(value(single, 0.1, 0), value(single, 0.1, 0, kUngated));
}

// The level rule (level_trust.hpp): a lower level the model believes (cov
// 0.95) but whose pairs with the top level disagree in sign in the right
// half of the box is not probed there — the top level is worth more — and
// still is in the left half, where its pairs agree. Without pairs, or with
// trust_radius 0, the value is the model's alone, bit for bit.
TEST(FailureSearch, LevelThatDisagreesInOneHalfIsNotProbedThere) {
  HandMadeModel m = two_levels(0.5, 0.95);
  const double untrusting_value = value(m, 0.75, 0, kUngated);
  const nlohmann::json model_alone = {{"evidence_radius", 0.0}, {"trust_radius", 0.0}};
  EXPECT_EQ(untrusting_value, value(m, 0.75, 0, model_alone));  // no pair yet
  for (double x : {0.1, 0.2, 0.3, 0.4}) {  // the same sign on both levels
    m.observations.push_back({x, 0, x < 0.25 ? -0.1 : 0.3});
    m.observations.push_back({x + 0.005, 1, x < 0.25 ? -0.2 : 0.4});  // within the tolerance 0.01
  }
  for (double x : {0.6, 0.7, 0.8, 0.9}) {  // the cheap level fails, the top does not (refuted)
    m.observations.push_back({x, 0, -0.1});
    m.observations.push_back({x, 1, 0.3});
  }
  m.observations.push_back({0.5, 1, 0.2});  // a top-level run with no cheap partner: no pair
  for (double x : {0.65, 0.75, 0.85}) {
    EXPECT_GT(value(m, x, 0, model_alone), value(m, x, 1, model_alone)) << x;  // the model alone would probe
    EXPECT_LT(value(m, x, 0, kUngated), value(m, x, 1, kUngated)) << x;
    EXPECT_LT(value(m, x, 0, kUngated), 0.5 * value(m, x, 0, model_alone)) << x;
  }
  for (double x : {0.15, 0.25}) {
    EXPECT_GT(value(m, x, 0, kUngated), value(m, x, 1, kUngated)) << x;
    EXPECT_GT(value(m, x, 0, kUngated), 0.8 * value(m, x, 0, model_alone)) << x;
  }
  // The skill by hand at x = 0.75: s = max(0, 2 a - 1) with a = (2 + sum of
  // the agreeing pairs' weights) / (2 + sum of all), r = 0.2; a lookahead
  // whose beta is s times the model's (MatchesMonteCarlo checks the lookahead).
  double agree = 2.0, total = 2.0;
  for (const auto &o : m.observations) {
    if (o.level != 0) continue;
    const double w = std::exp(-(0.75 - o.x) * (0.75 - o.x) / (2 * 0.04));
    total += w;
    agree += (o.x < 0.5) * w;
  }
  const double s = std::max(0.0, 2 * agree / total - 1);
  const auto probe = fs::probe_then_confirm(0.5, 1.0, s * 0.95, 0.5, 0.0, 48);
  EXPECT_NEAR(value(m, 0.75, 0, kUngated), probe.reward / (1.0 + 5.0 * probe.go), 1e-15);
}

// The same on the AR1 GP: a lower level with eta = 0 (independent of the
// top) is worth less than the top level; with eta = 1 and a small gap, more.
TEST(FailureSearch, IndependentLowerLevelOfTheGpIsWorthLess) {
  const std::vector<Observation> data = {{{0.1}, 0, 1.0}, {{0.5}, 0, 0.4}, {{0.9}, 0, 1.2},
                                         {{0.1}, 1, 1.1}, {{0.9}, 1, 1.3}};
  Prior coupled, independent;
  independent.eta = 0.0;
  independent.gap_variance = 1.0;
  const FixedModel a(1, 2, data, coupled, {1.0, 5.0}, {0.0}, {1.0}), b(1, 2, data, independent, {1.0, 5.0}, {0.0}, {1.0});
  AcquisitionInstance acq = bundled().create_acquisition("failure-search", kUngated);  // no failure observed
  const double x = 0.7;
  acq.prepare(a.api(), 0);
  const double coupled_low = acq.evaluate(&x, 1, 0, nullptr), coupled_top = acq.evaluate(&x, 1, 1, nullptr);
  acq.prepare(b.api(), 0);
  const double independent_low = acq.evaluate(&x, 1, 0, nullptr), independent_top = acq.evaluate(&x, 1, 1, nullptr);
  EXPECT_GT(coupled_low, coupled_top);
  EXPECT_LT(independent_low, independent_top);
  EXPECT_GT(coupled_low, independent_low);
}

// Values depend on rho only through mean / sd: the same at every output scale.
TEST(FailureSearch, InvariantUnderTheScaleOfRobustness) {
  HandMadeModel m;
  m.belief = {[](double x) { return Belief{0.2 - x, 0.8}; }, [](double x) { return Belief{0.5 - x, 0.5 + x}; }};
  m.cov_with_top = {[](double x) { return 0.4 + 0.3 * x; }, [](double x) { return 0.5 + x; }};
  m.costs = {1.0, 5.0};
  m.noise = {0.01, 0.0};
  m.confirmed = {0.95};
  m.observations = {{0.4, 0, -0.3}, {0.7, 1, 0.2}};  // the evidence gate reads their signs
  for (const nlohmann::json &config : {nlohmann::json{}, nlohmann::json{{"evidence_radius", 0.3}}}) {
    m.scale = 1.0;
    std::vector<double> reference;
    for (double x : {0.05, 0.3, 0.6, 0.9})
      for (uint32_t level : {0u, 1u}) reference.push_back(value(m, x, level, config));
    for (double scale : {1e-6, 1e-3, 1e3, 1e6}) {
      m.scale = scale;
      size_t k = 0;
      for (double x : {0.05, 0.3, 0.6, 0.9})
        for (uint32_t level : {0u, 1u}) {
          EXPECT_NEAR(value(m, x, level, config), reference[k], 1e-12 * reference[k])
              << config.dump() << " " << scale << " " << x << " " << level;
          ++k;
        }
    }
    for (double r : reference) EXPECT_GT(r, 0.0);
  }
}

TEST(FailureSearch, DeterministicAndIndependentOfTheSeed) {
  HandMadeModel m = two_levels(0.2, 0.8);
  m.observations = {{0.3, 0, -0.1}, {0.8, 0, 0.5}};  // the evidence gate in play
  AcquisitionInstance a = bundled().create_acquisition("failure-search"),
                      b = bundled().create_acquisition("failure-search");
  a.prepare(*m.api(), 3);
  b.prepare(*m.api(), 4);
  for (double x : {0.1, 0.4, 0.8})
    for (uint32_t level : {0u, 1u}) EXPECT_EQ(a.evaluate(&x, 1, level, nullptr), b.evaluate(&x, 1, level, nullptr));
}

// ABI 1.1: the host serves the confirmed set; a 1.0-sized table does not.
TEST(FailureSearch, HostServesTheConfirmedSet) {
  auto gp = std::make_shared<mfal::model::MultiFidelityGp>(2, 1);
  mfal::model::ConfirmedSet set;
  set.x = {{0.1, 0.2}, {0.7, 0.4}};
  set.y = {-0.5, -0.01};
  set.distinct_tolerance = 0.02;
  const mfal::model::HostModel host(gp, {5.0}, {0.0, 0.0}, {1.0, 1.0}, set);
  const mfal::sdk::ModelView view(host.api());
  ASSERT_TRUE(view.has_confirmed());
  ASSERT_EQ(view.num_confirmed(), 2u);
  std::vector<double> x;
  double y;
  view.confirmed(1, x, y);
  EXPECT_EQ(x, (std::vector<double>{0.7, 0.4}));
  EXPECT_EQ(y, -0.01);
  EXPECT_EQ(view.distinct_tolerance(), 0.02);
  EXPECT_THROW(view.confirmed(2, x, y), mfal::sdk::Error);
  EXPECT_NE(std::string(host.api()->last_error(host.api()->model)).find("confirmed counterexample 2 of 2"),
            std::string::npos);

  mfal_model_api old = *host.api();
  old.struct_size = MFAL_STRUCT_SIZE(mfal_model_api, last_error);
  const mfal::sdk::ModelView old_view(&old);
  EXPECT_FALSE(old_view.has_confirmed());
  EXPECT_EQ(old_view.num_confirmed(), 0u);
  EXPECT_THROW(old_view.confirmed(0, x, y), mfal::sdk::StateError);

  // Without a campaign: an empty set, every point distinct.
  const mfal::model::HostModel bare(gp, {5.0}, {0.0, 0.0}, {1.0, 1.0});
  EXPECT_EQ(mfal::sdk::ModelView(bare.api()).num_confirmed(), 0u);
  EXPECT_EQ(mfal::sdk::ModelView(bare.api()).distinct_tolerance(), 0.0);
  set.x.pop_back();  // one point for two values
  EXPECT_THROW(mfal::model::HostModel(gp, {5.0}, {0.0, 0.0}, {1.0, 1.0}, set), mfal::sdk::InvalidArgument);
}

namespace {

// A three-dimensional two-level GP with 12 observations, several failing at
// either level (the evidence gate in play), and the points between them
// where the tests below evaluate (at an observed input the variance is a
// difference of nearly equal numbers whose rounding the square root
// magnifies).
FixedModel three_dimensional_model() {
  std::vector<Observation> data;
  for (int i = 0; i < 12; ++i) {
    const std::vector<double> x = {std::fmod(0.37 * i, 1.0), std::fmod(0.61 * i + 0.2, 1.0), std::fmod(0.13 * i, 1.0)};
    const double f = forrester(x[0]) + 2 * x[1] - x[2] - 0.5;
    data.push_back({x, i % 3 == 0 ? 1u : 0u, i % 3 == 0 ? f : 0.8 * f + 0.3});
  }
  return FixedModel(3, 2, data, Prior{}, {1.0, 5.0}, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
}

// count points of the box from the R3 low-discrepancy sequence (Roberts
// 2018), started at offset.
std::vector<double> points_between(size_t count, double offset) {
  const double step[3] = {0.8191725134, 0.6710436067, 0.5497004779};
  std::vector<double> xs;
  for (size_t i = 0; i < count; ++i)
    for (double a : step) xs.push_back(std::fmod(offset + a * static_cast<double>(i + 1), 1.0));
  return xs;
}

}  // namespace

// A lower level's value from the model's joint posterior of (f_l(x),
// f_T(x)) is the one from predict at both levels plus cross_covariance (the
// same formulas, the same kernel values; the two-column solve and its
// products sum in another order): equal to rounding, measured 2.4e-15
// relative at most. The bound, 1e-12, leaves room for a posterior variance
// that is a small difference of O(1) prior terms; a wrong entry is far
// outside it (the two levels' variances swapped: 0.11).
TEST(FailureSearch, JointPosteriorGivesTheValuesOfPredictAndCrossCovariance) {
  const FixedModel model = three_dimensional_model();
  const mfal_model_api &api = model.api();
  AcquisitionInstance acq = bundled().create_acquisition("failure-search");
  acq.prepare(api, 0);
  const std::vector<double> xs = points_between(60, 0.4);
  double largest_difference = 0.0;
  size_t informative = 0;
  for (size_t i = 0; i < 60; ++i) {
    const double *x = &xs[3 * i];
    double mean, var, level_mean, level_var, cov;
    const uint32_t low = 0;
    ASSERT_EQ(api.predict(api.model, x, 1, &mean, &var, nullptr, nullptr), MFAL_OK);
    ASSERT_EQ(api.cross_covariance(api.model, x, 1, x, &low, 1, &cov, nullptr), MFAL_OK);
    ASSERT_EQ(api.predict(api.model, x, 0, &level_mean, &level_var, nullptr, nullptr), MFAL_OK);
    const double sd = std::sqrt(std::max(var, 0.0));
    const double beta = cov / std::sqrt(std::max(level_var, 0.0) + api.noise_variance(api.model, 0));
    const fs::ProbeOutcome probe = fs::probe_then_confirm(mean, sd, beta, 0.5, fs::normal_quantile(0.5), 48);
    const double reference = probe.reward / (1.0 + 5.0 * probe.go);
    const double v = acq.evaluate(x, 3, 0, nullptr);
    EXPECT_NEAR(v, reference, 1e-12 * reference) << "point " << i;
    if (reference > 0.0) largest_difference = std::max(largest_difference, std::abs(v - reference) / reference);
    informative += reference > 1e-3;
  }
  EXPECT_GE(informative, 10u);  // not a set of zeros
  std::printf("largest relative difference %.3g\n", largest_difference);
}

// evaluate_batch: a lower-level point takes evaluate's own joint call, so
// its value is evaluate's bit for bit; the top-level points take one
// batched prediction, whose kernel block (vectorised exp) and multi-column
// solve round differently, so those agree to rounding (1e-12 of the
// largest value, the bound the optimiser's batched test uses for every
// acquisition; the variance's cancellation magnifies it with n and d: on
// the 7-D bench problem the largest difference is 1.4e-14 of the largest
// value at n = 20, 6.7e-13 at 60 and 5.6e-12 at 120, as for EI, 2.1e-12);
// on a host without batched predictions (1.1) every value is evaluate's. A
// confirmed counterexample at one of the points zeroes it in both.
TEST(FailureSearch, BatchedEvaluateGivesTheSinglePointValues) {
  const FixedModel fixed = three_dimensional_model();
  const std::vector<double> xs = points_between(64, 0.5);
  mfal::model::ConfirmedSet confirmed;
  confirmed.x = {{xs[3 * 6], xs[3 * 6 + 1], xs[3 * 6 + 2]}, {xs[3 * 7], xs[3 * 7 + 1], xs[3 * 7 + 2]}};
  confirmed.y = {-0.1, -0.2};
  confirmed.distinct_tolerance = 0.01;
  const mfal::model::HostModel host(std::make_shared<mfal::model::MultiFidelityGp>(fixed.gp()), {1.0, 5.0},
                                    {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, confirmed);
  mfal_model_api old = *host.api();
  old.struct_size = MFAL_STRUCT_SIZE(mfal_model_api, distinct_tolerance);
  std::vector<uint32_t> levels;
  for (size_t i = 0; i < 64; ++i) levels.push_back(i % 3 == 0 ? 0u : 1u);
  for (const mfal_model_api *api : {host.api(), static_cast<const mfal_model_api *>(&old)}) {
    const bool batched_host = api == host.api();
    AcquisitionInstance acq = bundled().create_acquisition("failure-search");
    ASSERT_TRUE(acq.has_batch());
    acq.prepare(*api, 0);
    std::vector<double> values(64, NAN);
    acq.evaluate_batch(xs.data(), 64, 3, levels.data(), values.data(), nullptr);
    double largest = 0.0;
    for (double v : values) largest = std::max(largest, v);
    EXPECT_GT(largest, 0.0);
    for (size_t i = 0; i < 64; ++i) {
      const double single = acq.evaluate(&xs[3 * i], 3, levels[i], nullptr);
      if (levels[i] == 0 || !batched_host)
        EXPECT_EQ(values[i], single) << "point " << i << " level " << levels[i];
      else
        EXPECT_NEAR(values[i], single, 1e-12 * largest) << "point " << i;
    }
    EXPECT_EQ(values[6], 0.0);  // at a confirmed counterexample (level 0)
    EXPECT_EQ(values[7], 0.0);  // and at the other (top level)
  }
}

// The phase rule. No failure seen (no observation below 0, nothing
// confirmed): rare failures, P(f_T < 0) = Phi(-40) (3.7e-350, below the
// smallest double) left of 0.5 and Phi(-30) right of it. The coverage value
// is 0 on the left; the search value is exp((log P - log c) / 16) everywhere
// (log P from long double erfc, independent of the plugin's log Phi), so the
// box keeps its ranking and the right wins.
TEST(FailureSearchPhase, NoFailureSeenTheSearchValueRanksByFailureChance) {
  HandMadeModel m = single_level({0.0, 1.0});
  m.belief = {[](double x) { return x < 0.5 ? Belief{40.0, 1.0} : Belief{60.0, 4.0}; }};
  m.observations = {{0.3, 0, 2.0}, {0.7, 0, 5.0}};  // safe
  auto reference = [](double z, double cost) {
    const long double log_p = std::log(0.5L * std::erfc(static_cast<long double>(-z) / std::sqrt(2.0L)));
    return static_cast<double>(std::exp((log_p - std::log(static_cast<long double>(cost))) / 16.0L));
  };
  const nlohmann::json automatic = {{"phase", "auto"}};
  EXPECT_EQ(value(m, 0.2, 0), 0.0);  // the default, coverage: underflow
  EXPECT_EQ(value(m, 0.2, 0), value(m, 0.2, 0, {{"phase", "coverage"}}));
  EXPECT_NEAR(value(m, 0.2, 0, automatic), reference(-40.0, 5.0), 1e-13 * reference(-40.0, 5.0));
  EXPECT_NEAR(value(m, 0.8, 0, automatic), reference(-30.0, 5.0), 1e-13 * reference(-30.0, 5.0));
  EXPECT_GT(value(m, 0.8, 0, automatic), value(m, 0.2, 0, automatic));
  EXPECT_EQ(value(m, 0.8, 0, automatic), value(m, 0.8, 0, {{"phase", "search"}}));
}

// Two levels, no failure seen, rare failures on both (means 12 and 40, sd
// 1), the cheap level (cost 1) telling the top level's sign well
// (covariance 0.999), the top level at cost 10. A probe is worth the larger
// of its lookahead and the chance that it shows a failure of its own level,
// each per its cost, in the log domain (reference: long double erfc; the
// lookahead's R taken as threshold G where the plugin's double R
// underflows, at mean 40); probing first wins. The top level keeps the
// evidence gate: at the probed safe point 0.8 (e = 1) it is worth 1 / 0.05
// times the value at 0.5 (e = the floor), in L.
TEST(FailureSearchPhase, NoFailureSeenCheapProbesLeadInTheLogDomain) {
  auto log_cdf = [](long double z) { return std::log(0.5L * std::erfc(-z / std::sqrt(2.0L))); };
  for (double mean : {12.0, 40.0}) {
    HandMadeModel m = two_levels(mean, 0.999);
    m.belief[0] = [mean](double) { return Belief{mean, 1.0}; };
    m.costs = {1.0, 10.0};
    m.observations = {{0.8, 0, 3.0}, {0.2, 0, 2.5}};
    const nlohmann::json automatic = {{"phase", "auto"}};
    const double probe = value(m, 0.5, 0, automatic), top = value(m, 0.5, 1, automatic);
    EXPECT_GT(probe, top) << mean;
    const long double log_go = log_cdf(-mean / 0.999L);  // q(0.5) = 0
    const fs::ProbeOutcome o = fs::probe_then_confirm(mean, 1.0, 0.999, 0.5, 0.0, 48);
    const long double log_reward = o.reward > 1e-300 ? std::log(static_cast<long double>(o.reward)) : log_go + std::log(0.5L);
    const long double lookahead = log_reward - std::log(1.0L + 10.0L * std::exp(log_go));
    const long double own = log_cdf(-mean) - std::log(1.0L + 10.0L * std::exp(log_cdf(-mean)));
    const double expected = static_cast<double>(std::exp(std::max(lookahead, own) / 16.0L));
    EXPECT_NEAR(probe, expected, 1e-9 * expected) << mean;
    const double expected_top = static_cast<double>(std::exp((std::log(0.05L) + log_cdf(-mean) - std::log(10.0L)) / 16.0L));
    EXPECT_NEAR(top, expected_top, 1e-9 * expected_top) << mean;
    EXPECT_NEAR(16.0 * std::log(value(m, 0.8, 1, automatic) / top), -std::log(0.05), 1e-9) << mean;
  }
}

// The `falsify` preset's first phase on a needle: no failure seen, rare
// failures on both levels (cheap mean 30 + 400 (x - 0.3)^2, top mean 35 +
// 400 (x - 0.7)^2, sd 1, covariance 0.9), a cheap level at 1:100. The
// search value seeks the cheap level's minimum: over a grid of 101 points
// and both levels its largest value is the probe at x = 0.3, the cheap
// values fall away from it on both sides (to 0.5), and no top-level run (gated:
// nothing failed yet) comes near it, not even at the top level's own
// minimum. The coverage value underflows to 0 on the cheap level there.
TEST(FailureSearchPhase, NoFailureSeenTheSearchSeeksTheCheapLevelsMinimum) {
  HandMadeModel m = two_levels(0.0, 0.9);
  m.belief[0] = [](double x) { return Belief{30.0 + 400.0 * (x - 0.3) * (x - 0.3), 1.0}; };
  m.belief[1] = [](double x) { return Belief{35.0 + 400.0 * (x - 0.7) * (x - 0.7), 1.0}; };
  m.costs = {1.0, 100.0};
  m.observations = {{0.05, 0, 55.0}, {0.95, 0, 190.0}};  // the design: safe
  const nlohmann::json preset = {{"phase", "auto"}, {"skip_refuted", true}};
  double best = -1.0, best_x = -1.0, best_top = -1.0;
  uint32_t best_level = 2;
  std::vector<double> cheap;
  for (int i = 0; i <= 100; ++i) {
    const double x = 0.01 * i;
    cheap.push_back(value(m, x, 0, preset));
    const double top = value(m, x, 1, preset);
    best_top = std::max(best_top, top);
    for (uint32_t level : {0u, 1u}) {
      const double v = level == 0 ? cheap.back() : top;
      if (v > best) {
        best = v;
        best_x = x;
        best_level = level;
      }
    }
  }
  EXPECT_EQ(best_level, 0u);
  EXPECT_NEAR(best_x, 0.3, 1e-12);
  for (int i = 1; i <= 50; ++i) {  // past 0.55 the lookahead to the top level's minimum leads the probe's value
    if (i <= 30) EXPECT_GT(cheap[i], cheap[i - 1]) << i;
    else EXPECT_LT(cheap[i], cheap[i - 1]) << i;
  }
  // In L = 16 log value: the probe at 0.3 leads the best top-level run by
  // more than the gate's log(1 / 0.05) (its own failure chance alone:
  // log Phi(-30) - log Phi(-35) + log 100 is about 170).
  EXPECT_GT(16.0 * std::log(best / best_top), 100.0);
  EXPECT_EQ(value(m, 0.3, 0, {{"skip_refuted", true}}), 0.0);  // coverage: underflow, a flat box
}

// Once a failure is seen on any level, or a counterexample is confirmed,
// coverage takes over: "auto" gives the coverage value (the default
// "coverage") bit for bit, on both levels, gate and penalty included.
TEST(FailureSearchPhase, AFailureSeenOrConfirmedHandsOverToCoverage) {
  HandMadeModel m = two_levels(0.5, 0.9);
  m.observations = {{0.8, 0, 0.4}, {0.3, 1, 0.6}};
  const nlohmann::json automatic = {{"phase", "auto"}};
  EXPECT_NE(value(m, 0.5, 1, automatic), value(m, 0.5, 1));  // no failure yet: search
  for (int variant = 0; variant < 2; ++variant) {
    HandMadeModel seen = m;
    if (variant == 0) seen.observations.push_back({0.1, 0, -0.05});  // a cheap failure
    else seen.confirmed = {0.9};                                        // a confirmed one
    for (double x : {0.05, 0.5, 0.8, 0.95})
      for (uint32_t level : {0u, 1u}) EXPECT_EQ(value(seen, x, level, automatic), value(seen, x, level)) << variant;
  }
  EXPECT_THROW(bundled().create_acquisition("failure-search", {{"phase", "first"}}), std::exception);
}

// The spend balance (phase.hpp): no failure seen, a cheap level at cost 1
// (its probes leading: rare failures, covariance 0.999) and a top level at
// cost 10. A probe costs the fit 1/30 of a top-level run (the default
// probe_cost_floor): 30 safe probes have cost what one top-level run does
// and the probe keeps its value (the value without the balance, bit for
// bit; so do 11, past the top run's cost in simulation); at 31 the probe is
// worth 0, the top level's value unchanged, so the search runs the top
// level; one safe top-level run reopens the probes. The same counts at
// 1:100; with probe_cost_floor 0 there is no balance. A failure seen
// (coverage) or search_balance false: the value without it.
TEST(FailureSearchPhase, CheapProbesStopWhenTheyHaveOutspentTheTopLevel) {
  const nlohmann::json automatic = {{"phase", "auto"}};
  const nlohmann::json unbalanced = {{"phase", "auto"}, {"search_balance", false}};
  auto model = [](double top_cost, int probes) {
    HandMadeModel m = two_levels(12.0, 0.999);
    m.belief[0] = [](double) { return Belief{12.0, 1.0}; };
    m.costs = {1.0, top_cost};
    for (int i = 0; i < probes; ++i) m.observations.push_back({0.005 + 0.009 * i, 0, 3.0});
    return m;
  };
  HandMadeModel within = model(10.0, 30), over = model(10.0, 31), eleven = model(10.0, 11);
  const double probe = value(within, 0.5, 0, automatic);
  EXPECT_GT(probe, 0.0);
  EXPECT_EQ(probe, value(within, 0.5, 0, unbalanced));
  EXPECT_GT(probe, value(within, 0.5, 1, automatic));  // probing leads while it may
  EXPECT_EQ(value(eleven, 0.5, 0, automatic), value(eleven, 0.5, 0, unbalanced));
  EXPECT_EQ(value(over, 0.5, 0, automatic), 0.0);
  EXPECT_GT(value(over, 0.5, 0, unbalanced), value(over, 0.5, 1, automatic));  // without the balance: probes still lead
  EXPECT_EQ(value(over, 0.5, 1, automatic), value(over, 0.5, 1, unbalanced));
  EXPECT_GT(value(over, 0.5, 1, automatic), 0.0);
  HandMadeModel reopened = over;
  reopened.observations.push_back({0.95, 1, 4.0});  // a safe top-level run
  EXPECT_EQ(value(reopened, 0.5, 0, automatic), value(reopened, 0.5, 0, unbalanced));
  EXPECT_GT(value(reopened, 0.5, 0, automatic), 0.0);
  HandMadeModel far = model(100.0, 30), far_over = model(100.0, 31);
  EXPECT_EQ(value(far, 0.5, 0, automatic), value(far, 0.5, 0, unbalanced));
  EXPECT_GT(value(far, 0.5, 0, automatic), 0.0);
  EXPECT_EQ(value(far_over, 0.5, 0, automatic), 0.0);
  const nlohmann::json no_floor = {{"phase", "auto"}, {"probe_cost_floor", 0.0}};
  EXPECT_EQ(value(far_over, 0.5, 0, no_floor), value(far_over, 0.5, 0, {{"phase", "auto"}, {"probe_cost_floor", 0.0}, {"search_balance", false}}));
  EXPECT_GT(value(far_over, 0.5, 0, no_floor), 0.0);
  HandMadeModel seen = model(10.0, 40);
  seen.belief[1] = [](double) { return Belief{0.5, 1.0}; };  // the coverage value does not underflow here
  seen.observations.push_back({0.99, 0, -0.1});              // a cheap failure: coverage
  EXPECT_EQ(value(seen, 0.5, 0, automatic), value(seen, 0.5, 0));
  EXPECT_GT(value(seen, 0.5, 0, automatic), 0.0);
  EXPECT_THROW(bundled().create_acquisition("failure-search", {{"search_balance", 1}}), std::exception);
}

// The search phase's batched values are its single-point values (lower
// levels bit for bit, top level to the batched prediction's rounding).
TEST(FailureSearchPhase, BatchedSearchValuesAreTheSinglePointValues) {
  const FixedModel fixed = three_dimensional_model();
  const std::vector<double> xs = points_between(32, 0.5);
  std::vector<uint32_t> levels;
  for (size_t i = 0; i < 32; ++i) levels.push_back(i % 2 ? 1u : 0u);
  AcquisitionInstance acq = bundled().create_acquisition("failure-search", {{"phase", "search"}});
  acq.prepare(fixed.api(), 0);
  std::vector<double> values(32, NAN);
  acq.evaluate_batch(xs.data(), 32, 3, levels.data(), values.data(), nullptr);
  for (size_t i = 0; i < 32; ++i) {
    const double single = acq.evaluate(&xs[3 * i], 3, levels[i], nullptr);
    EXPECT_GT(single, 0.0);
    if (levels[i] == 0) EXPECT_EQ(values[i], single) << i;
    else EXPECT_NEAR(values[i], single, 1e-12 * single) << i;
  }
}

// A lower level whose counterexample the host counts as the top level's as
// found (prefix_levels.hpp: a confirmed point with the lower observation's
// x and robustness and no top-level run there) is worth its own failure
// probability per its own cost where that beats the lookahead; before such
// a counterexample, or when the top level ran at that point (a
// confirmation), the value is the lookahead's, bit for bit.
TEST(FailureSearch, PrefixLevelCounterexampleIsWorthItsOwnFailureProbability) {
  HandMadeModel m = two_levels(0.5, 0.3);  // P_l = 0.5 everywhere, a weak lookahead
  const double x = 0.2, c = 0.9;
  const double lookahead = value(m, x, 0, kUngated);
  const auto probe = fs::probe_then_confirm(0.5, 1.0, 0.3, 0.5, 0.0, 48);
  EXPECT_NEAR(lookahead, probe.reward / (1.0 + 5.0 * probe.go), 1e-15);
  m.observations.push_back({c, 0, -1.0});  // the hand-made confirmed set serves y = -1
  m.confirmed = {c};
  const double penalty = 1.0 - std::exp(-0.5 * (x - c) * (x - c) / (0.2 * 0.2));
  const double counted = value(m, x, 0, kUngated);
  EXPECT_NEAR(counted, penalty * 0.5 / 1.0, 1e-12);
  EXPECT_GT(counted, 2.0 * penalty * lookahead);
  HandMadeModel plain = two_levels(0.5, 0.3);
  EXPECT_NEAR(value(m, x, 1, kUngated), value(plain, x, 1, kUngated) * penalty, 1e-15);  // top: only the penalty
  HandMadeModel confirmation = m;  // the same point also run on the top level: a confirmation, not a prefix
  confirmation.observations.push_back({c, 1, -1.0});
  EXPECT_NEAR(value(confirmation, x, 0, kUngated), penalty * lookahead, 1e-12);
  HandMadeModel other = m;  // a confirmed robustness that is not the lower observation's
  other.observations.back().y = -0.5;
  EXPECT_NEAR(value(other, x, 0, kUngated), penalty * lookahead, 1e-12);
  m.scale = 1e3;  // the rule reads exact values, at every output scale
  EXPECT_NEAR(value(m, x, 0, kUngated), counted, 1e-12);
}

// The exploration share (exploration.hpp) on a hand-made model of two
// failure intervals, [0.1, 0.3] found (a confirmed top-level failure at
// 0.2) and [0.6, 0.8] not: the model is surer of a failure at 0.28, beside
// the found one (mean -2), than at 0.7 (mean -0.5), on both levels (costs 1
// and 10; a thin penalty, so that only the rule tells the two apart).
// Without the rule the top-level run at 0.28 leads; while the share is
// unspent a top-level run is worth 0 and a probe at 0.7 leads over one at
// 0.28, each worth phi (1 - P_T(midpoint)) P_l / (c_l + c_T P_l) in the
// search value's log domain (computed here from the beliefs). Once the
// probes since the confirmed failure have cost more than the share of the
// top-level runs since it (probes at 1 and, at 1:100, at the probe cost
// floor, 100 / 30; a safe top-level run at a probe's point counts as the
// probes'), a probe is worth 0 and a top-level run its coverage value bit
// for bit; probes before the failure do not count; nothing confirmed, or
// one level: the value without the rule.
TEST(FailureSearchExploration, AFoundRegionsNeighbourhoodIsNoLongerPreferred) {
  auto belief = [](double x) {
    if (x >= 0.1 && x <= 0.3) return Belief{-2.0, 1.0};
    if (x >= 0.6 && x <= 0.8) return Belief{-0.5, 1.0};
    return Belief{2.0, 1.0};
  };
  auto model = [&](double top_cost) {
    HandMadeModel m;
    m.belief = {belief, belief};
    m.cov_with_top = {[](double) { return 0.9; }, [](double) { return 1.0; }};
    m.costs = {1.0, top_cost};
    m.noise = {0.0, 0.0};
    m.observations = {{0.95, 0, 3.0}, {0.5, 0, 2.0}, {0.2, 1, -0.5}};  // two safe probes, then the failure
    m.confirmed = {0.2};
    return m;
  };
  const nlohmann::json thin = {{"penalty_radius", 0.01}}, share = {{"penalty_radius", 0.01}, {"explore_share", 0.25}};
  HandMadeModel m = model(10.0);
  EXPECT_GT(value(m, 0.28, 1, thin), value(m, 0.7, 1, thin));  // the coverage value harvests the found region
  EXPECT_GT(value(m, 0.28, 1, thin), value(m, 0.7, 0, thin));
  auto phi = [](double x) { return 1.0 - std::exp(-0.5 * (x - 0.2) * (x - 0.2) / (0.01 * 0.01)); };
  auto expected = [&](double x, double probe_cost, double top_cost) {
    const double mid = belief(0.5 * (x + 0.2)).mean, p = normal_cdf(-belief(x).mean);
    const double log_value = std::log(phi(x) * (1.0 - normal_cdf(-mid))) + std::log(p) - std::log(probe_cost + top_cost * p);
    return std::exp(log_value / 16.0);
  };
  for (double x : {0.28, 0.5, 0.7}) EXPECT_EQ(value(m, x, 1, share), 0.0) << x;
  EXPECT_NEAR(value(m, 0.28, 0, share), expected(0.28, 1.0, 10.0), 1e-12);
  EXPECT_NEAR(value(m, 0.7, 0, share), expected(0.7, 1.0, 10.0), 1e-12);
  EXPECT_GT(value(m, 0.7, 0, share), 1.2 * value(m, 0.28, 0, share));
  // One top-level run (10) since the failure pays for 2.5 probes: two keep exploring, three do not.
  auto after = [&](double top_cost, int probes) {
    HandMadeModel a = model(top_cost);
    a.observations.push_back({0.9, 1, 1.0});
    for (int i = 0; i < probes; ++i) a.observations.push_back({0.4 + 0.01 * i, 0, 1.5});
    return a;
  };
  HandMadeModel two = after(10.0, 2), three = after(10.0, 3);
  EXPECT_EQ(value(two, 0.28, 1, share), 0.0);
  EXPECT_NEAR(value(two, 0.7, 0, share), expected(0.7, 1.0, 10.0), 1e-12);
  for (double x : {0.28, 0.7}) {
    EXPECT_EQ(value(three, x, 1, share), value(three, x, 1, thin)) << x;  // the top level harvests
    EXPECT_EQ(value(three, x, 0, share), 0.0) << x;                      // and no probe is made
    EXPECT_GT(value(three, x, 0, thin), 0.0) << x;
  }
  // At 1:100 a probe counts 100 / 30: seven keep exploring (23.3 <= 25), eight (26.7) do not.
  HandMadeModel seven = after(100.0, 7), eight = after(100.0, 8);
  EXPECT_NEAR(value(seven, 0.7, 0, share), expected(0.7, 100.0 / 30.0, 100.0), 1e-12);
  EXPECT_EQ(value(seven, 0.7, 1, share), 0.0);
  EXPECT_EQ(value(eight, 0.7, 0, share), 0.0);
  EXPECT_EQ(value(eight, 0.28, 1, share), value(eight, 0.28, 1, thin));
  EXPECT_GT(value(eight, 0.28, 1, share), 0.0);
  // A failing probe's confirmation that did not fail counts on the probes' side (1 + 10 > 2.5); one that
  // failed on the top level too counts as a top-level run (1 <= 0.25 x 20).
  HandMadeModel refuted = after(10.0, 0), agreed = after(10.0, 0);
  refuted.observations.insert(refuted.observations.end(), {{0.45, 0, -0.3}, {0.45, 1, 0.4}});
  agreed.observations.insert(agreed.observations.end(), {{0.45, 0, -0.3}, {0.45, 1, -0.2}});
  EXPECT_EQ(value(refuted, 0.7, 0, share), 0.0);
  EXPECT_EQ(value(refuted, 0.28, 1, share), value(refuted, 0.28, 1, thin));
  EXPECT_GT(value(refuted, 0.28, 1, share), 0.0);
  EXPECT_NEAR(value(agreed, 0.7, 0, share), expected(0.7, 1.0, 10.0), 1e-12);
  EXPECT_EQ(value(agreed, 0.28, 1, share), 0.0);
  // Nothing confirmed on the top level yet (a cheap failure only): no exploration.
  HandMadeModel unconfirmed = model(10.0);
  unconfirmed.observations = {{0.2, 0, -0.5}};
  unconfirmed.confirmed.clear();
  EXPECT_EQ(value(unconfirmed, 0.7, 0, share), value(unconfirmed, 0.7, 0, thin));
  EXPECT_EQ(value(unconfirmed, 0.28, 1, share), value(unconfirmed, 0.28, 1, thin));
  // One level: nothing to explore with.
  HandMadeModel one = single_level(Belief{-0.5, 1.0});
  one.observations = {{0.2, 0, -0.5}};
  one.confirmed = {0.2};
  EXPECT_EQ(value(one, 0.7, 0, share), value(one, 0.7, 0, thin));
  EXPECT_THROW(bundled().create_acquisition("failure-search", {{"explore_share", -0.1}}), std::exception);
}
