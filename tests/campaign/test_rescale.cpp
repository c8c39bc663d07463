// A whole campaign does not depend on the unit of the robustness: the same
// MF-BO campaign on the Forrester plugins, with the specification's
// robustness multiplied by 1e-6 … 1e6 (the formula's constant), proposes the
// same points at the same levels with every bundled acquisition.
#include "campaign/engine.hpp"
#include "campaign/model_step.hpp"
#include "campaign/system.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <sstream>

namespace mfal::campaign {
namespace {

using nlohmann::json;

struct RescaleCase {
  const char *name;
  const char *acquisition;
  const char *config;  // acquisition_config
  double x_tolerance;  // on |dx| in the unit box
};

std::vector<Evaluation> scaled_run(const RescaleCase &acq, const std::string &scale) {
  json doc = json::parse(R"J({"system": {"levels": ["forrester-low", "forrester-high"]},
                             "initial": {"points": [4, 2]}, "budget": {"iterations": 6}})J");
  doc["system"]["specification"] = {{"formula", "always (" + scale + " * y >= 0)"}};
  doc["method"] = {{"name", "mfbo"}, {"acquisition", acq.acquisition}, {"acquisition_config", json::parse(acq.config)}};
  const Campaign c = parse_campaign(doc, "forrester-rescaled.json");
  System system(c, test::registry());
  Engine engine(engine_config(c, c.methods[0], 11, system.space().lower, system.space().upper, system.costs()),
                make_proposer(c, c.methods[0], system, test::registry(), 11));
  while (auto r = engine.ask()) engine.tell(*r, system.evaluate(r->x, r->level, r->seed));
  return engine.evaluations();
}

class Rescale : public ::testing::TestWithParam<RescaleCase> {};

TEST_P(Rescale, ProposalsDoNotDependOnTheUnitOfTheRobustness) {
  const RescaleCase acq = GetParam();
  const std::string acquisition = acq.name;
  const std::vector<Evaluation> unit = scaled_run(acq, "1");
  size_t searched = 0;
  for (const auto &e : unit) searched += e.request.phase == Phase::search;
  ASSERT_EQ(searched, 6u);
  for (const char *scale : {"1e-6", "1e-3", "1e3", "1e6"}) {
    const std::vector<Evaluation> run = scaled_run(acq, scale);
    ASSERT_EQ(run.size(), unit.size()) << acquisition << " at " << scale;
    double worst = 0.0;
    for (size_t i = 0; i < run.size(); ++i) {
      EXPECT_EQ(run[i].request.level, unit[i].request.level) << acquisition << " at " << scale << ", evaluation " << i;
      ASSERT_EQ(run[i].request.x.size(), 1u);
      const double dx = std::abs(run[i].request.x[0] - unit[i].request.x[0]);  // x in [0, 1]
      worst = std::max(worst, dx);
      EXPECT_LE(dx, acq.x_tolerance) << acquisition << " at " << scale << ", evaluation " << i;
      if (dx == 0.0)  // the same point: the robustness is the scale's multiple
        EXPECT_NEAR(run[i].result.robustness / std::stod(scale), unit[i].result.robustness,
                    1e-12 * (1 + std::abs(unit[i].result.robustness)))
            << acquisition << " at " << scale << ", evaluation " << i;
    }
    std::cout << acquisition << " at " << scale << ": " << run.size() << " evaluations, largest |dx| " << worst << "\n";
  }
}

// The proposals agree to 1e-6 of the box (measured at most 8e-7: the local
// searches' stopping tolerance). Entropy search's later proposals agree only
// to 1e-5 … 5e-4 (main at 8d5616b), and so does a scale of 1 + 1 ulp, while
// scales 2, 0.5 and 1024 agree bit for bit: rounding is amplified, not a
// unit. It starts in the hyperparameter fit (relative stop 1e-4, 150
// evaluations per start): data 4e-9 apart give hyperparameters 2e-3 apart
// after the fourth search step; a fit stopped at 1e-12 brings entropy search
// to 4.4e-7. Its tolerance here is what was measured, with margin.
INSTANTIATE_TEST_SUITE_P(Acquisitions, Rescale,
                         ::testing::Values(RescaleCase{"entropy_search", "entropy-search", "{}", 2e-3},
                                           RescaleCase{"mes", "mes", "{}", 1e-6}, RescaleCase{"ei", "ei", "{}", 1e-6},
                                           RescaleCase{"lcb", "lcb", "{}", 1e-6},
                                           RescaleCase{"random", "random", "{}", 1e-6},
                                           RescaleCase{"failure_search", "failure-search", "{}", 1e-6}),
                         [](const auto &p) { return std::string(p.param.name); });

}  // namespace
}  // namespace mfal::campaign
