// The failure-search acquisition end to end: small MF campaigns confirm
// counterexamples in several failure regions inside their total-cost
// budget, with no separate confirmation phase: the Forrester pair (two
// failure intervals on the top level, a cheap level that never fails) and
// the four-branch series system (four regions, a biased cheap level), also
// with the efficacy suite's design of cheap points only.
#include "analysis/efficacy.hpp"
#include "campaign/runner.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <vector>

namespace mfal::campaign {
namespace {

// campaigns/failure-search/test/<name>.json run into a scratch folder (2 seeds per method).
CampaignRecord run_test_campaign(const std::string &name, size_t methods = 1) {
  const auto dir = test::scratch_dir("failure-search-" + name);  // one per test: ctest runs them in parallel
  const Campaign c = load_campaign(test::campaign_file("failure-search/test/" + name + ".json"));
  CampaignRecord record = run_campaign(c, test::registry(), dir, RunOptions{false, 2, true});
  EXPECT_EQ(record.runs.size(), c.seeds.size() * methods);
  return record;
}

TEST(FailureSearchCampaign, ConfirmsCounterexamplesInBothFailureIntervals) {
  const CampaignRecord record = run_test_campaign("forrester-failure-search");
  for (const RunRecord &run : record.runs) {
    double cost = 0.0;
    int in_first = 0, in_second = 0, low = 0;
    for (const Evaluation &e : run.evaluations) {
      cost += e.result.cost;
      EXPECT_NE(e.request.phase, Phase::confirm);
      if (e.request.level == 0) ++low;
      if (e.request.level != 1 || !(e.result.robustness < 0.0)) continue;
      const double x = e.request.x[0];
      // Independent of the plugin: where (6x-2)^2 sin(12x-4) < 0.
      EXPECT_TRUE((x > 0.0715 && x < 0.3335) || (x > 0.595 && x < 0.8575)) << x;
      in_first += x < 0.5;
      in_second += x > 0.5;
    }
    EXPECT_LE(cost, 60.0 + 1e-9) << "seed " << run.seed;
    EXPECT_GE(in_first, 1) << "seed " << run.seed;
    EXPECT_GE(in_second, 1) << "seed " << run.seed;
    EXPECT_GE(in_first + in_second, 4) << "seed " << run.seed;
  }
}

// Four-branch limit state and its branches, written out independently of
// the simulator plugin (Echard et al. 2011, p = 7).
std::vector<double> four_branches(double x1, double x2) {
  const double s = std::sqrt(2.0), d = x1 - x2;
  return {3 + d * d / 10 - (x1 + x2) / s, 3 + d * d / 10 + (x1 + x2) / s, d + 7 / s, -d + 7 / s};
}

// The branches that fail at the run's top-level counterexamples (each one
// checked against the independent limit state).
std::set<long> four_branch_regions(const RunRecord &run) {
  std::set<long> regions;
  for (const Evaluation &e : run.evaluations) {
    if (e.request.level != 1 || !(e.result.robustness < 0.0)) continue;
    const auto g = four_branches(e.request.x[0], e.request.x[1]);
    EXPECT_LT(*std::min_element(g.begin(), g.end()), 0.0);
    regions.insert(std::min_element(g.begin(), g.end()) - g.begin());
  }
  return regions;
}

double run_cost(const RunRecord &run) {
  double cost = 0.0;
  for (const Evaluation &e : run.evaluations) cost += e.result.cost;
  return cost;
}

TEST(FailureSearchCampaign, FindsSeveralFourBranchRegions) {
  const CampaignRecord record = run_test_campaign("four-branch-failure-search");
  for (const RunRecord &run : record.runs) {
    EXPECT_LE(run_cost(run), 100.0 + 1e-9);
    EXPECT_GE(four_branch_regions(run).size(), 3u) << "seed " << run.seed;
  }
}

// The efficacy suite's failure-search design: cheap points only. The AR1
// model then starts without a top-level observation, every top-level run is
// the acquisition's choice, and the first confirmation comes after the
// cheap design plus a few top-level runs, not after a top-level design.
// Regions over 4 seeds, not a bar per run: at this budget one run in eight
// stays with the two diagonal branches (MF seed 0 since the campaign's fit is
// polished, fit.hpp), while the others find all four.
TEST(FailureSearchCampaign, CheapOnlyDesignConfirmsEarlyInSeveralRegions) {
  const CampaignRecord record = run_test_campaign("four-branch-cheap-design", 2);
  std::map<std::string, std::vector<size_t>> regions_by_method;
  for (const RunRecord &run : record.runs) {
    for (const Evaluation &e : run.evaluations)
      if (e.request.level == 1) EXPECT_EQ(e.request.phase, Phase::search);
    EXPECT_LE(run_cost(run), 60.0 + 1e-9);
    const size_t regions = four_branch_regions(run).size();
    EXPECT_GE(regions, 2u) << run.label << " seed " << run.seed;
    regions_by_method[run.label].push_back(regions);
    const RunEfficacy eff = run_efficacy(run, record);
    ASSERT_TRUE(eff.first_confirmed_cost.has_value()) << run.label << " seed " << run.seed;
    // At most the cheap design (4, MF only) and three top-level runs of cost
    // 5: less than a top-level design of 3 (15) plus a first search run.
    EXPECT_LE(*eff.first_confirmed_cost, (run.method == MethodKind::mfbo ? 4.0 : 0.0) + 3 * 5.0) << run.label << " seed " << run.seed;
  }
  for (const auto &[label, regions] : regions_by_method) {
    ASSERT_EQ(regions.size(), 4u) << label;
    EXPECT_GE(std::accumulate(regions.begin(), regions.end(), size_t{0}), 3u * regions.size()) << label;  // 3 of 4 on average
  }
}

// `"method": "falsify"` end to end on the benchmark family, one instance
// per stratum type (a rare failure set, a high dimension, each cheap-level
// quality), cost ratio 1:10, 30 exact runs' worth of total cost, one seed:
// every run confirms a real counterexample (the exact level's robustness
// below 0, with a region label of the instance) inside its budget. Beside
// it, the same search without its first phase and its confirmations (phase
// "coverage", confirm "never"): the preset's search for any failure, each
// failing probe confirmed where it failed, reaches the first real
// counterexample for less cost over the six (measured: 24.8 exact runs
// against 37.3; less on each of them).
TEST(FailureSearchCampaign, FalsifyFindsAFailureOnEveryStratumTypeOfTheFamily) {
  const std::vector<nlohmann::json> instances = {
      {{"instance", 101}, {"dimension", 3}, {"regions", 2}, {"volume", 0.002}, {"cheap", "faithful"}},
      {{"instance", 102}, {"dimension", 16}, {"regions", 2}, {"volume", 0.04}, {"cheap", "faithful"}},
      {{"instance", 103}, {"dimension", 4}, {"regions", 2}, {"volume", 0.01}, {"cheap", "biased"}},
      {{"instance", 104}, {"dimension", 4}, {"regions", 2}, {"volume", 0.01}, {"cheap", "shifted"}},
      {{"instance", 105}, {"dimension", 4}, {"regions", 2}, {"volume", 0.01}, {"cheap", "missing"}},
      {{"instance", 106}, {"dimension", 4}, {"regions", 2}, {"volume", 0.01}, {"cheap", "spurious"}}};
  double to_first = 0.0, to_first_without = 0.0;  // exact runs' worth of cost to the first real counterexample
  for (const auto &config : instances) {
    nlohmann::json cheap = config, exact = config;
    cheap["level"] = "cheap";
    exact["level"] = "exact";
    const nlohmann::json doc = {
        {"system",
         {{"levels", {{{"simulator", "family-cheap"}, {"config", cheap}, {"cost", 1}},
                      {{"simulator", "family-exact"}, {"config", exact}, {"cost", 10}}}},
          {"specification", {{"formula", "always (y >= 0)"}}}}},
        {"methods", {"falsify", {{"name", "falsify"},
                                 {"label", "coverage only"},
                                 {"confirm", "never"},
                                 {"acquisition_config", {{"phase", "coverage"}}}}}},
        {"seeds", {0}},
        {"evaluation", {{"isolation", "in-process"}}}};
    const Campaign c = parse_campaign(doc, "family.json");
    const auto dir = test::scratch_dir("falsify-family-" + std::to_string(config["instance"].get<int>()));
    const CampaignRecord record = run_campaign(c, test::registry(), dir, RunOptions{false, 1, true});
    ASSERT_EQ(record.runs.size(), 2u);
    for (const RunRecord &run : record.runs) {
      const RunEfficacy eff = run_efficacy(run, record);
      EXPECT_LE(eff.total_cost, 300.0 + 1e-9) << config.dump();
      EXPECT_TRUE(eff.confirmed == 0 || eff.regions_exact) << config.dump();
      EXPECT_LE(eff.regions_found, config["regions"].get<int>()) << config.dump();
      if (run.label != "falsify") {
        to_first_without += eff.first_confirmed_cost.value_or(eff.total_cost) / 10.0;
        continue;
      }
      EXPECT_GE(eff.confirmed, 1) << config.dump();
      to_first += eff.first_confirmed_cost.value_or(eff.total_cost) / 10.0;
      int confirmations = 0;
      for (const Evaluation &e : run.evaluations) confirmations += e.request.phase == Phase::confirm;
      EXPECT_GE(confirmations, 1) << config.dump();  // confirm "immediately"
    }
  }
  EXPECT_LT(to_first, 0.8 * to_first_without) << to_first << " " << to_first_without;
}

// Methods with their own iteration caps at one total cost, on a family
// instance at cost ratio 1:30 (total cost 3 exact runs): MF-BO with
// "iterations": 5 makes at most 5 search iterations, and `falsify`, whose
// cap is what the total cost pays for on the cheap level, spends its total
// cost (it ends only when the next evaluation it chooses is not affordable:
// within one exact run of the budget), whatever share of it goes to probes.
TEST(FailureSearchCampaign, FalsifySpendsItsTotalCostBesideACappedMethod) {
  nlohmann::json cheap = {{"instance", 105}, {"dimension", 4}, {"regions", 2}, {"volume", 0.01}, {"cheap", "missing"}};
  nlohmann::json exact = cheap;
  cheap["level"] = "cheap";
  exact["level"] = "exact";
  const nlohmann::json doc = {
      {"system",
       {{"levels", {{{"simulator", "family-cheap"}, {"config", cheap}, {"cost", 1}},
                    {{"simulator", "family-exact"}, {"config", exact}, {"cost", 30}}}},
        {"specification", {{"formula", "always (y >= 0)"}}}}},
      {"methods", {{{"name", "mfbo"}, {"label", "capped"}, {"acquisition", "ei"}, {"iterations", 5},
                    {"initial_points", {4, 1}}},
                   "falsify"}},
      {"budget", {{"total_cost", 90}}},
      {"seeds", {0}},
      {"evaluation", {{"isolation", "in-process"}}}};
  const Campaign c = parse_campaign(doc, "caps.json");
  const auto dir = test::scratch_dir("falsify-caps");
  const CampaignRecord record = run_campaign(c, test::registry(), dir, RunOptions{false, 1, true});
  ASSERT_EQ(record.runs.size(), 2u);
  for (const RunRecord &run : record.runs) {
    int search = 0;
    for (const Evaluation &e : run.evaluations) search += e.request.phase == Phase::search;
    const RunEfficacy eff = run_efficacy(run, record);
    EXPECT_LE(eff.total_cost, 90.0 + 1e-9) << run.label;
    if (run.label == "capped") {
      EXPECT_LE(search, 5);
      if (search < 5) EXPECT_GT(eff.total_cost, 90.0 - 30.0);  // the total cost ended it first
    } else {
      EXPECT_GT(eff.total_cost, 90.0 - 30.0) << search;
    }
  }
}

}  // namespace
}  // namespace mfal::campaign
