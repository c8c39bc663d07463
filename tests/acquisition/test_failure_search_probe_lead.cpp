// Failure search's probe lead (phase.hpp, config `probe_lead`): in the
// search phase a top-level run is worth 0 while the top level has cost more
// than the probes (each at probe_cost) minus one top-level run; then, and
// with the rule off, the value is the one before, bit for bit. A probe's
// value never changes; a failure seen (coverage) ends the rule.
#include <algorithm>
#include "fixture.hpp"
#include "hand_made_model.hpp"
#include "phase.hpp"

#include <gtest/gtest.h>

using namespace mfal::acquisition::test;
using mfal::plugin::AcquisitionInstance;
namespace fs = mfal::plugins::failure_search;

namespace {

const nlohmann::json kLead = {{"phase", "auto"}, {"probe_lead", true}};
const nlohmann::json kNoLead = {{"phase", "auto"}};

double lead_value(HandMadeModel &model, double x, uint32_t level, const nlohmann::json &config) {
  AcquisitionInstance acq = bundled().create_acquisition("failure-search", config);
  acq.prepare(*model.api(), 1);
  return acq.evaluate(&x, 1, level, nullptr);
}

// No failure seen: a top level N(1, 1) everywhere (P_T = Phi(-1), a value
// that does not underflow), a cheap level N(3, 1) correlated 0.9 with it, at
// costs 1 and top_cost; `probes` safe cheap observations, `tops` safe
// top-level ones away from them.
HandMadeModel searching(double top_cost, int probes, int tops) {
  HandMadeModel m;
  m.belief = {[](double) { return Belief{3.0, 1.0}; }, [](double) { return Belief{1.0, 1.0}; }};
  m.cov_with_top = {[](double) { return 0.9; }, [](double) { return 1.0; }};
  m.costs = {1.0, top_cost};
  m.noise = {0.0, 0.0};
  for (int i = 0; i < probes; ++i) m.observations.push_back({0.6 + 0.01 * i, 0, 3.0});
  for (int i = 0; i < tops; ++i) m.observations.push_back({0.05 + 0.01 * i, 1, 2.0});
  return m;
}

// Whether the top level waits at x = 0.3 (far from every observation): its
// value 0 with the rule, and > 0 and unchanged otherwise; the probe's value
// the same with and without the rule either way.
void expect_waits(HandMadeModel m, bool waits, const char *what) {
  const double without = lead_value(m, 0.3, 1, kNoLead);
  ASSERT_GT(without, 0.0) << what;
  if (waits) EXPECT_EQ(lead_value(m, 0.3, 1, kLead), 0.0) << what;
  else EXPECT_EQ(lead_value(m, 0.3, 1, kLead), without) << what;
  const double probe = lead_value(m, 0.3, 0, kNoLead);
  EXPECT_GT(probe, 0.0) << what;
  EXPECT_EQ(lead_value(m, 0.3, 0, kLead), probe) << what;
}

}  // namespace

// At 1:10 a probe costs 1: after a design of 4 probes the top level waits
// (0 + 10 > 4), and until the probes have cost one top-level run (9: waits,
// 10: runs); after one safe top-level run until they have cost two (19, 20).
// At 1:100 a probe costs the floor, 100 / 30: 29 probes (96.7) wait, and the
// balance's other side (31 probes, past a top-level run at the fit's price)
// never meets a waiting top level. Off (the plugin's default): the value
// before at every count.
TEST(FailureSearchProbeLead, TheTopLevelWaitsUntilTheProbesHaveCostOneTopLevelRunMore) {
  expect_waits(searching(10.0, 4, 0), true, "1:10, the design");
  expect_waits(searching(10.0, 9, 0), true, "1:10, 9 probes");
  expect_waits(searching(10.0, 10, 0), false, "1:10, 10 probes");
  expect_waits(searching(10.0, 10, 1), true, "1:10, 10 probes, 1 top-level run");
  expect_waits(searching(10.0, 19, 1), true, "1:10, 19 probes, 1 top-level run");
  expect_waits(searching(10.0, 20, 1), false, "1:10, 20 probes, 1 top-level run");
  expect_waits(searching(100.0, 29, 0), true, "1:100, 29 probes");
  HandMadeModel over = searching(100.0, 31, 0);
  EXPECT_EQ(lead_value(over, 0.3, 0, kLead), 0.0);  // the balance: no probe now
  EXPECT_GT(lead_value(over, 0.3, 1, kLead), 0.0);  // and the top level runs
  EXPECT_EQ(lead_value(over, 0.3, 1, kLead), lead_value(over, 0.3, 1, kNoLead));
  HandMadeModel design = searching(10.0, 4, 0);
  EXPECT_EQ(lead_value(design, 0.3, 1, {{"phase", "auto"}, {"probe_lead", false}}), lead_value(design, 0.3, 1, kNoLead));
  EXPECT_THROW(bundled().create_acquisition("failure-search", {{"probe_lead", "yes"}}), std::exception);
}

// A failure seen on the cheap level hands over to coverage: the rule does
// not act (the coverage value, bit for bit, with 4 probes at 1:10).
TEST(FailureSearchProbeLead, AFailureSeenEndsIt) {
  HandMadeModel m = searching(10.0, 4, 0);
  m.observations.push_back({0.9, 0, -0.5});
  for (double x : {0.3, 0.9}) {
    EXPECT_EQ(lead_value(m, x, 1, kLead), lead_value(m, x, 1, kNoLead)) << x;
    EXPECT_EQ(lead_value(m, x, 1, kLead), lead_value(m, x, 1, {})) << x;  // coverage
  }
  EXPECT_GT(lead_value(m, 0.9, 1, kLead), 0.0);
}

// Where no lower level may be probed (cut, past its balance or its share)
// the top level never waits: the search would have nothing to run.
TEST(FailureSearchProbeLead, NoProbeAllowedTheTopLevelDoesNotWait) {
  HandMadeModel m = searching(10.0, 4, 0);
  const mfal::sdk::ModelView view(m.api());
  const auto probe_cost = [&](uint32_t level) { return std::max(view.cost(level), view.cost(1) / 30.0); };
  EXPECT_TRUE(fs::top_waits_for_probes(view, probe_cost, [](uint32_t) { return true; }));
  EXPECT_FALSE(fs::top_waits_for_probes(view, probe_cost, [](uint32_t) { return false; }));
  EXPECT_TRUE(fs::top_waits(9.999, 0.0, 10.0));
  EXPECT_FALSE(fs::top_waits(10.0, 0.0, 10.0));
  EXPECT_FALSE(fs::top_waits(20.0, 10.0, 10.0));
}
