// The failure-search acquisition end to end: a small MF campaign on the
// Forrester pair (two failure intervals on the top level, a cheap level
// that never fails) confirms counterexamples in both intervals inside its
// total-cost budget, with no separate confirmation phase.
#include "campaign/runner.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

namespace mfal::campaign {
namespace {

TEST(FailureSearchCampaign, ConfirmsCounterexamplesInBothFailureIntervals) {
  const auto dir = test::scratch_dir("failure-search") / "forrester";
  const Campaign c = load_campaign(test::campaign_file("test/forrester-failure-search.json"));
  const CampaignRecord record = run_campaign(c, test::registry(), dir, RunOptions{false, 2, true});
  ASSERT_EQ(record.runs.size(), 2u);
  for (const RunRecord &run : record.runs) {
    double cost = 0.0;
    int in_first = 0, in_second = 0, low = 0;
    for (const Evaluation &e : run.evaluations) {
      cost += e.result.cost;
      EXPECT_NE(e.request.phase, "confirm");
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

}  // namespace
}  // namespace mfal::campaign
