// What changed between two runs' inputs, as pointers into the campaign file:
// run_inputs' layout mapped back (parameters by name, a level's simulator,
// the method's place, the formula), and which changes are budget growth.
#include "campaign/campaign.hpp"
#include "campaign/run_changes.hpp"

#include <gtest/gtest.h>

namespace mfal::campaign {
namespace {

using nlohmann::json;

json campaign_doc() {
  return json::parse(R"J({
    "system": {"levels": ["forrester-low", "forrester-high"], "specification": {"formula": "always (y >= 0)"}},
    "space": {"params": {"x": {"lower": 0.1}}},
    "methods": [{"name": "random"}, {"name": "mfbo", "acquisition": "ei"}],
    "budget": {"iterations": 10, "cost": 50}
  })J");
}

std::vector<InputChange> changes(const json &before, const json &after) {
  const Campaign a = parse_campaign(before, "c.json"), b = parse_campaign(after, "c.json");
  return input_changes(run_inputs(a, a.methods[1], 0), run_inputs(b, b.methods[1], 0), b.methods[1].pointer);
}

std::vector<std::string> pointers(const std::vector<InputChange> &cs) {
  std::vector<std::string> out;
  for (const auto &c : cs) out.push_back(c.pointer);
  return out;
}

TEST(RunChanges, PointersIntoTheCampaignFile) {
  json after = campaign_doc();
  after["space"]["params"]["x"]["lower"] = 0.2;
  after["system"]["levels"][1] = "forrester-low";
  after["system"]["specification"]["formula"] = "always (y >= 1)";
  after["methods"][1]["optimizer"] = {{"starts", 9}};
  const auto cs = changes(campaign_doc(), after);
  EXPECT_EQ(pointers(cs), (std::vector<std::string>{"/methods/1/optimizer/starts", "/space/params/x/lower",
                                                    "/system/levels/1", "/system/specification/formula"}));
  EXPECT_EQ(cs[1].was, "0.1");
  EXPECT_EQ(cs[1].now, "0.2");
  EXPECT_EQ(cs[2].was, "\"forrester-high\"");
  EXPECT_FALSE(only_budgets_grew(cs));
  EXPECT_EQ(describe({cs[1]}, "c.json"), "  c.json:/space/params/x/lower: was 0.1, now 0.2\n");
  // A parameter added: the list of them changed.
  after = campaign_doc();
  after["space"]["params"]["z"] = json::object();
  EXPECT_EQ(pointers(changes(campaign_doc(), after)), std::vector<std::string>{"/space/params"});
}

TEST(RunChanges, OnlyRaisedOrLiftedBudgetsAreGrowth) {
  auto with_budget = [](json budget) {
    json doc = campaign_doc();
    doc["budget"] = std::move(budget);
    return doc;
  };
  const json before = with_budget({{"iterations", 10}, {"cost", 50}, {"total_cost", 80}});
  for (const json &grown : {with_budget({{"iterations", 11}, {"cost", 50}, {"total_cost", 80}}),
                            with_budget({{"iterations", 10}, {"cost", nullptr}, {"total_cost", 90}}),
                            with_budget({{"iterations", 10}, {"cost", 51}})}) {
    const auto cs = changes(before, grown);
    EXPECT_TRUE(only_budgets_grew(cs)) << grown.dump() << "\n" << describe(cs, "c.json");
  }
  for (const json &shrunk : {with_budget({{"iterations", 9}, {"cost", 50}, {"total_cost", 80}}),
                             with_budget({{"iterations", 20}, {"cost", 49}, {"total_cost", 80}})}) {
    const auto cs = changes(before, shrunk);
    EXPECT_FALSE(only_budgets_grew(cs)) << shrunk.dump();
  }
  // A limit where there was none is a smaller budget.
  const auto added = changes(with_budget({{"iterations", 10}}), with_budget({{"iterations", 10}, {"total_cost", 80}}));
  EXPECT_FALSE(only_budgets_grew(added));
  EXPECT_EQ(describe(added, "c.json"), "  c.json:/budget/total_cost: was absent, now 80.0 (a smaller budget)\n");
  EXPECT_FALSE(only_budgets_grew({}));  // nothing changed: not an extension
}

}  // namespace
}  // namespace mfal::campaign
