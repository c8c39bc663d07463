// The level cut (model.level_cut "sign", model/level_cut.hpp) on the
// sparse model's warm refits: a cheap level sin(6 pi x) / 2 seen at five
// points, failing at 0.3 and 0.9, with three safe top-level runs beside its
// failures, is cut at the full refit and again at each warm refit that
// starts from it, so failure search (which never probes a cut level)
// proposes the top level at every one. A warm refit fitted without the
// rule frees the cut scale and the level is probed again.
#include "campaign/model_step.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mfal::campaign {
namespace {

using nlohmann::json;

// n cheap points (i + 0.5) / n with robustness sin(6 pi x) / 2, then the
// top-level runs at three of its failures, all safe.
Observations refuted_level(size_t n) {
  Observations d;
  auto add = [&](double x, uint32_t level, double y) {
    d.x.push_back({x});
    d.level.push_back(level);
    d.y.push_back(y);
    d.predicates.push_back({y});
    d.phase.push_back(Phase::search);
    d.iteration.push_back(0);
    d.index.push_back(d.y.size() - 1);
  };
  for (size_t i = 0; i < n; ++i) {
    const double x = (static_cast<double>(i) + 0.5) / static_cast<double>(n);
    add(x, 0, 0.5 * std::sin(6.0 * M_PI * x));
  }
  add(0.25, 1, 0.3);
  add(0.5833, 1, 0.4);
  add(0.9167, 1, 0.2);
  d.asking = d.size();
  return d;
}

Campaign cutting_campaign(const std::string &rule) {
  json doc = json::parse(R"J({"system": {"levels": ["forrester-low", "forrester-high"],
                                        "specification": {"formula": "always (y >= 0)"}},
                             "method": {"name": "mfbo", "acquisition": "failure-search"}})J");
  doc["model"] = {{"approximation", "sparse"}, {"inducing_points", 8}, {"fit_points", 6}, {"refit_every", 1}};
  if (!rule.empty()) doc["model"]["level_cut"] = rule;
  return parse_campaign(doc, "cut.json");
}

const ProposerSpace kTwoLevels{{0.0}, {1.0}, {1.0, 5.0}, {}, 0};

TEST(SparseLevelCut, AWarmRefitCutsTheLevelTheFullRefitCut) {
  const Observations data = refuted_level(5);
  const Campaign with = cutting_campaign("sign");
  auto proposer = make_proposer(with, with.methods[0], kTwoLevels, test::registry(), 5);
  // Iteration 1 refits from the full start set, 2 to 4 from the refit before.
  for (int it = 1; it <= 4; ++it) EXPECT_EQ(proposer->propose(data, it, 40 + it).level, 1u) << it;
  // Without the rule the same data are probed on the cheap level: the cut is what keeps it off.
  const Campaign without = cutting_campaign("");
  proposer = make_proposer(without, without.methods[0], kTwoLevels, test::registry(), 5);
  for (int it = 1; it <= 4; ++it) EXPECT_EQ(proposer->propose(data, it, 40 + it).level, 0u) << it;
}

}  // namespace
}  // namespace mfal::campaign
