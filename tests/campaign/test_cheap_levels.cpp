// The truncated-horizon levels on the real systems (simulator, policy and
// specification plugins): the short level's trace is the exact level's
// prefix, so for a safety formula (always, and, or) its robustness bounds
// the exact one's from above — a prefix counterexample is a real one — and
// for `eventually` from below (a prefix may fail where the episode does not).
#include "campaign/system.hpp"
#include "config/json_file.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

#include <random>

namespace mfal::campaign {
namespace {

System two_levels(const nlohmann::json &low, const std::string &top, const std::string &controller, const std::string &spec) {
  const nlohmann::json doc = {
      {"system", {{"levels", {low, top}}, {"controller", controller}, {"specification", spec}}}};
  return System(parse_campaign(doc, spec + ".json"), test::registry());
}

struct Pairs {
  int points = 0, strict = 0;  // strict: the two robustness values differ
  int low_fails_top_not = 0, top_fails_low_not = 0;
};

// Uniform points of the box (seed 0); checks that the low level's trace is
// the top level's first rows and that rho_low >= rho_top (upper_bound) or
// rho_low <= rho_top.
Pairs compare(System &s, int points, bool upper_bound) {
  std::mt19937_64 rng(0);
  Pairs p;
  for (int i = 0; i < points; ++i) {
    std::vector<double> x;
    for (size_t k = 0; k < s.space().dim(); ++k)
      x.push_back(std::uniform_real_distribution<double>(s.space().lower[k], s.space().upper[k])(rng));
    Trace low_trace, top_trace;
    const EvalResult low = s.evaluate(x, 0, uint64_t(i), &low_trace), top = s.evaluate(x, 1, uint64_t(i), &top_trace);
    EXPECT_LE(low_trace.signals.size(), top_trace.signals.size());
    for (size_t t = 0; t < low_trace.signals.size() && t < top_trace.signals.size(); ++t)
      EXPECT_EQ(low_trace.signals[t], top_trace.signals[t]) << "point " << i << " row " << t;
    if (upper_bound) EXPECT_GE(low.robustness, top.robustness) << "point " << i;
    else EXPECT_LE(low.robustness, top.robustness) << "point " << i;
    ++p.points;
    p.strict += low.robustness != top.robustness;
    p.low_fails_top_not += low.robustness < 0 && !(top.robustness < 0);
    p.top_fails_low_not += top.robustness < 0 && !(low.robustness < 0);
  }
  return p;
}

TEST(TruncatedHorizon, CartpolePrefixRobustnessBoundsTheWholeEpisodes) {
  System s = two_levels("cartpole-short", "cartpole", "policy-cartpole", "spec-cartpole-code");
  const Pairs p = compare(s, 60, true);
  EXPECT_EQ(p.low_fails_top_not, 0);  // no spurious counterexample
  EXPECT_GT(p.strict, 0);              // the prefix does not see everything
}

// The twentieth of the episode (cartpole-short20, 20 of 400 steps): a prefix
// level too, with no spurious counterexample and fewer of the failures.
TEST(TruncatedHorizon, CartpoleTwentiethIsAPrefixLevelWithoutSpuriousCounterexamples) {
  System s = two_levels("cartpole-short20", "cartpole", "policy-cartpole", "spec-cartpole-code");
  EXPECT_EQ(s.prefix_levels(), (std::vector<bool>{true, false}));
  const Pairs p = compare(s, 60, true);
  EXPECT_EQ(p.low_fails_top_not, 0);
  EXPECT_GT(p.strict, 0);
}

TEST(TruncatedHorizon, LanderPrefixRobustnessBoundsTheWholeEpisodes) {
  // Most episodes end (land or crash) within the manifest's 300 steps: a
  // 100-step prefix, so that the prefix misses some.
  const nlohmann::json low = {{"simulator", "lunarlander-short"}, {"config", {{"max_steps", 100}}}};
  System s = two_levels(low, "lunarlander", "policy-lunarlander", "spec-lunarlander-rare");
  const Pairs p = compare(s, 12, true);
  EXPECT_EQ(p.low_fails_top_not, 0);
  EXPECT_GT(p.strict, 0);
}

TEST(TruncatedHorizon, EventuallyIsBoundedTheOtherWay) {
  // "the goal is reached": a prefix may end before the car gets there.
  System s = two_levels("mountaincar-short", "mountaincar", "policy-mountaincar", "spec-mountaincar-rare");
  const Pairs p = compare(s, 40, false);
  EXPECT_EQ(p.top_fails_low_not, 0);
  EXPECT_GT(p.low_fails_top_not, 0);  // spurious: the property is the formula's, not the level's
}

// Which levels take their counterexamples as the top level's: a manifest
// "prefix_of" the top level's simulator, as the manifests configure both,
// under a formula a prefix bounds from above.
TEST(PrefixLevels, OnlyAHonestPrefixUnderAPrefixMonotoneFormula) {
  EXPECT_EQ(two_levels("cartpole-short", "cartpole", "policy-cartpole", "spec-cartpole-code").prefix_levels(),
            (std::vector<bool>{true, false}));
  EXPECT_EQ(two_levels("lunarlander-short", "lunarlander", "policy-lunarlander", "spec-lunarlander-rare").prefix_levels(),
            (std::vector<bool>{true, false}));
  // eventually: a prefix may fail where the episode does not.
  EXPECT_EQ(two_levels("mountaincar-short", "mountaincar", "policy-mountaincar", "spec-mountaincar-rare").prefix_levels(),
            (std::vector<bool>{false, false}));
  // A campaign's config may change what the level computes.
  const nlohmann::json configured = {{"simulator", "cartpole-short"}, {"config", {{"max_steps", 100}}}};
  EXPECT_EQ(two_levels(configured, "cartpole", "policy-cartpole", "spec-cartpole-code").prefix_levels(),
            (std::vector<bool>{false, false}));
  // A level without "prefix_of" (the short horizon at the coarse step).
  EXPECT_EQ(two_levels("cartpole-3c-low", "cartpole", "policy-cartpole", "spec-cartpole-code").prefix_levels(),
            (std::vector<bool>{false, false}));
}

// A campaign on cart-pole with the short level: its counterexamples are
// counted as the top level's without a confirmation run (status "prefix"),
// and each of them is one: the top level at the same point and seed fails.
// The same campaign with the level's config written out (so not taken as a
// prefix) confirms them instead.
nlohmann::json prefix_campaign(const nlohmann::json &low) {
  return {{"name", "prefix"},
          {"system", {{"levels", {low, "cartpole"}}, {"controller", "policy-cartpole"}, {"specification", "spec-cartpole-code"}}},
          {"methods", {{{"name", "mfbo"}, {"acquisition", "ei"}}}},
          {"initial", {{"points", {60, 1}}}},
          {"budget", {{"iterations", 2}}},
          {"confirm", "immediately"},
          {"evaluation", {{"isolation", "in-process"}}},
          {"seeds", {0}}};
}

TEST(PrefixLevels, CounterexamplesNeedNoConfirmationAndAreReal) {
  const auto dir = test::scratch_dir("prefix-levels");
  test::write_text(dir / "prefix.json", prefix_campaign("cartpole-short").dump(2));
  auto r = test::run_mfal({"run", (dir / "prefix.json").string(), "--out", (dir / "prefix").string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto campaign = config::load_json_file(dir / "prefix" / "campaign.json");
  EXPECT_EQ(campaign.at("system").at("prefix_levels"), nlohmann::json::array({true, false}));
  const auto found = config::load_json_file(dir / "prefix" / "counterexamples.json").at("counterexamples");
  System top = two_levels("cartpole-short", "cartpole", "policy-cartpole", "spec-cartpole-code");
  int prefix = 0;
  for (const auto &c : found) {
    if (c.at("level") != 0) continue;
    EXPECT_EQ(c.at("status"), "prefix");
    std::vector<double> x;
    for (const auto &name : top.space().names) x.push_back(c.at("params").at(name).get<double>());
    ASSERT_EQ(x.size(), top.space().dim());
    // The journal's evaluation seed of that point.
    const auto lines = test::journal_without_times(dir / "prefix" / "runs" / "mf-bo" / "seed-0" / "journal.jsonl");
    uint64_t seed = 0;
    for (const auto &line : lines)
      if (line.value("type", std::string()) == "evaluation" && line.at("index") == c.at("evaluation"))
        seed = line.at("seed").get<uint64_t>();
    EXPECT_LT(top.evaluate(x, 1, seed).robustness, 0.0) << c.dump();
    ++prefix;
  }
  EXPECT_GT(prefix, 0) << "the design should find a counterexample on the short level";
  for (const auto &line : test::journal_without_times(dir / "prefix" / "runs" / "mf-bo" / "seed-0" / "journal.jsonl"))
    EXPECT_NE(line.value("phase", std::string()), "confirm") << line.dump();
  const auto summary = config::load_json_file(dir / "prefix" / "summary.json");
  EXPECT_GE(summary.at("runs").at(0).at("confirmed").get<int>(), prefix > 0 ? 1 : 0);

  // Written out, the same level is not taken as a prefix: its counterexamples are confirmed.
  const nlohmann::json configured = {{"simulator", "cartpole-short"}, {"config", {{"max_steps", 100}}}};
  test::write_text(dir / "confirmed.json", prefix_campaign(configured).dump(2));
  r = test::run_mfal({"run", (dir / "confirmed.json").string(), "--out", (dir / "confirmed").string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(config::load_json_file(dir / "confirmed" / "campaign.json").at("system").contains("prefix_levels"));
  int confirmations = 0;
  for (const auto &line : test::journal_without_times(dir / "confirmed" / "runs" / "mf-bo" / "seed-0" / "journal.jsonl"))
    confirmations += line.value("phase", std::string()) == "confirm";
  EXPECT_GT(confirmations, 0);
}

}  // namespace
}  // namespace mfal::campaign
