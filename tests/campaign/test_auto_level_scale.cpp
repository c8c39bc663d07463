// Level scale "auto" end to end (docs/campaigns.md): the efficacy suite's
// Hartmann campaign (multi-fidelity failure search, real plugins) records in
// every search request the form its model's refit kept, both forms occur,
// and the same campaign and seed repeat every decision; a campaign without
// the key writes no such field.
#include "campaign/runner.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace mfal::campaign {
namespace {

// Each search request of the run's journal: its point, level and recorded forms.
std::vector<nlohmann::json> search_decisions(const std::string &level_scale, const std::string &folder) {
  const auto file = test::campaign_file("efficacy/hartmann3-rare10-fs.json");
  nlohmann::json doc = nlohmann::json::parse(std::ifstream(file));
  doc["methods"] = nlohmann::json::array({doc["methods"][0]});  // the multi-fidelity one
  doc["seeds"] = {3};
  doc["budget"]["total_cost"] = 120.0;
  doc["model"]["level_scale"] = level_scale;
  doc["evaluation"] = {{"isolation", "in-process"}};
  doc.erase("$schema");
  const Campaign c = parse_campaign(doc, file.string());
  const auto out = test::scratch_dir(folder);
  run_campaign(c, test::registry(), out, RunOptions{false, 1, true});
  std::vector<nlohmann::json> decisions;
  for (const auto &entry : std::filesystem::recursive_directory_iterator(out)) {
    if (entry.path().filename() != "journal.jsonl") continue;
    std::ifstream in(entry.path());
    for (std::string line; std::getline(in, line);) {
      const nlohmann::json j = nlohmann::json::parse(line);
      if (j.at("type") != "evaluation" || j.at("phase") != "search") continue;
      decisions.push_back({j.at("x"), j.at("level"), j.value("level_scale", nlohmann::json())});
    }
  }
  return decisions;
}

TEST(AutoLevelScale, EverySearchRequestRecordsTheFormItsRefitKept) {
  const auto first = search_decisions("auto", "auto-level-scale-a");
  ASSERT_GT(first.size(), 10u);
  std::map<std::string, int> forms;
  for (const auto &d : first) {
    ASSERT_TRUE(d[2].is_array()) << d.dump();
    ASSERT_EQ(d[2].size(), 1u);  // one modelled component (type "whole")
    ++forms[d[2][0].get<std::string>()];
  }
  EXPECT_GT(forms["constant"], 0);
  EXPECT_GT(forms["linear"], 0);
  EXPECT_EQ(forms.size(), 2u);
  EXPECT_EQ(search_decisions("auto", "auto-level-scale-b"), first);  // deterministic
  for (const auto &d : search_decisions("constant", "auto-level-scale-constant")) EXPECT_TRUE(d[2].is_null());
}

}  // namespace
}  // namespace mfal::campaign
