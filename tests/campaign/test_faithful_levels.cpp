// Multi-fidelity failure search against the same acquisition on the top
// level alone, end to end on the efficacy suite's campaigns with a cheap
// level that pays, at equal total cost on the same seeds: a faithful cheap
// level ten times cheaper than the top (Hartmann 3-D below -3, 4.6 % of the
// box) and a truncated horizon eleven times cheaper whose counterexamples
// count without confirmation (cart-pole's first 20 steps). The figures over
// 30 seeds are in docs/benchmarks-multifidelity.md.
#include "analysis/efficacy.hpp"
#include "campaign/runner.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <string>

namespace mfal::campaign {
namespace {

// campaigns/efficacy/<name>.json on `seeds` seeds, with `total_cost`: each
// method's confirmed-per-cost by seed.
std::map<std::string, std::map<uint64_t, RunEfficacy>> run_efficacy_campaign(const std::string &name,
                                                                             const nlohmann::json &seeds,
                                                                             double total_cost) {
  const auto file = test::campaign_file("efficacy/" + name + ".json");
  nlohmann::json doc = nlohmann::json::parse(std::ifstream(file));
  doc["seeds"] = seeds;
  doc["budget"]["total_cost"] = total_cost;
  doc["evaluation"] = {{"isolation", "in-process"}};
  doc.erase("$schema");
  const Campaign c = parse_campaign(doc, file.string());
  const CampaignRecord record = run_campaign(c, test::registry(), test::scratch_dir("faithful-" + name),
                                             RunOptions{false, 2, true});
  std::map<std::string, std::map<uint64_t, RunEfficacy>> out;
  for (const RunRecord &run : record.runs) out[run.label][run.seed] = run_efficacy(run, record);
  return out;
}

// A faithful cheap level at 1:10: the multi-fidelity run confirms more per
// unit of total cost than the top level alone on every seed but at most one,
// and at least 1.3 times as much in sum, inside the same total cost.
TEST(FaithfulLevels, CheapFaithfulLevelBeatsTheTopLevelAlone) {
  auto runs = run_efficacy_campaign("hartmann3-rare10-fs", {0, 1, 2, 3, 4, 5}, 300.0);
  const auto &mf = runs.at("MF failure search"), &top = runs.at("BO failure search");
  ASSERT_EQ(mf.size(), 6u);
  ASSERT_EQ(top.size(), 6u);
  double sum_mf = 0.0, sum_top = 0.0;
  int behind = 0;
  for (const auto &[seed, e] : mf) {
    const RunEfficacy &t = top.at(seed);
    EXPECT_LE(e.total_cost, 300.0 + 1e-9);
    EXPECT_LE(t.total_cost, 300.0 + 1e-9);
    sum_mf += e.confirmed_per_cost;
    sum_top += t.confirmed_per_cost;
    behind += e.confirmed_per_cost < t.confirmed_per_cost;
  }
  EXPECT_LE(behind, 1);
  EXPECT_GE(sum_mf, 1.3 * sum_top) << sum_mf << " against " << sum_top;
}

// A prefix level: its counterexamples are counted as found, so the
// multi-fidelity run confirms several times what the top level alone does
// for the same total cost, most of them never run on the top level.
TEST(FaithfulLevels, PrefixLevelCounterexamplesPayAtTheirOwnCost) {
  auto runs = run_efficacy_campaign("cartpole-short20-fs", {0, 1}, 30.0);
  const auto &mf = runs.at("MF failure search"), &top = runs.at("BO failure search");
  for (const auto &[seed, e] : mf) {
    const RunEfficacy &t = top.at(seed);
    EXPECT_LE(e.total_cost, 30.0 + 1e-9);
    EXPECT_GE(e.confirmed, 3) << "seed " << seed;
    EXPECT_GE(e.confirmed_per_cost, 2.0 * t.confirmed_per_cost) << "seed " << seed;
  }
}

}  // namespace
}  // namespace mfal::campaign
