// The BO step's wiring, through a fixture acquisition that is flat
// everywhere (plugins/fx_flat_acquisition.cpp): the configured kappa reaches
// the host's LCB fallback, and every model table stays valid as long as
// model.h promises (until the next prepare, and through destroy).
#include "campaign/model_step.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

#include <malloc.h>

#include <cmath>
#include <iostream>

namespace mfal::campaign {
namespace {

using nlohmann::json;

const plugin::Registry &fixtures() {
  static const plugin::Registry r(std::vector<std::filesystem::path>{MFAL_CAMPAIGN_FIXTURE_DIR});
  return r;
}

Campaign flat_campaign(const json &acquisition_config, const std::string &fit = "map") {
  json doc = json::parse(R"J({"system": {"levels": ["forrester-high"],
                                        "specification": {"formula": "always (y >= 0)"}},
                             "method": {"name": "bo", "acquisition": "fx-flat"}})J");
  doc["method"]["acquisition_config"] = acquisition_config;
  doc["model"] = {{"fit", fit}};
  return parse_campaign(doc, "flat.json");
}

const ProposerSpace kUnitBox{{0.0}, {1.0}, {1.0}, {}, 0};

// n observations of (x - 0.3)² on [0.1, 0.5]: the mean is lowest near 0.3,
// the uncertainty largest far from the data, at x = 1.
Observations bowl_data(size_t n) {
  Observations d;
  for (size_t i = 0; i < n; ++i) {
    const double x = 0.1 + 0.4 * static_cast<double>(i) / static_cast<double>(n - 1);
    d.x.push_back({x});
    d.level.push_back(0);
    d.y.push_back((x - 0.3) * (x - 0.3));
    d.predicates.push_back({d.y.back()});
    d.phase.push_back(Phase::initial);
    d.iteration.push_back(0);
    d.index.push_back(i);
  }
  d.asking = n;
  return d;
}

double fallback_x(double kappa, const std::string &fit = "map") {
  const Campaign c = flat_campaign({{"kappa", kappa}}, fit);
  auto proposer = make_proposer(c, c.methods[0], kUnitBox, fixtures(), 3);
  return proposer->propose(bowl_data(5), 1, 17).x.at(0);
}

// kappa 0 exploits (the lowest mean, near 0.3), kappa 100 explores (the
// largest sd, the far end): a kappa fixed in the host gives one answer for
// both (the default 2 goes to the far end too).
TEST(ModelStep, TheConfiguredKappaReachesTheFlatFallback) {
  const double exploit = fallback_x(0.0), explore = fallback_x(100.0);
  std::cout << "flat fallback: kappa 0 -> x " << exploit << ", kappa 100 -> " << explore << "\n";
  EXPECT_NEAR(exploit, 0.3, 0.02);
  EXPECT_GT(explore, 0.95);
}

// model.fit reaches the fit: on these five points the MAP model's
// uncertainty is largest at the far end, while plain maximum likelihood
// (no lengthscale or noise prior) fits a model whose largest-uncertainty
// point (kappa 100) stays inside the data's range.
TEST(ModelStep, TheConfiguredFitReachesTheModel) {
  const double map = fallback_x(100.0, "map"), ml = fallback_x(100.0, "ml");
  std::cout << "flat fallback, kappa 100: MAP -> x " << map << ", ML -> " << ml << "\n";
  EXPECT_GT(map, 0.95);
  EXPECT_LT(ml, 0.5);
}

// The fixture reads the previous table at every prepare and the last one in
// destroy. Freed memory is overwritten (glibc's M_PERTURB), so a table
// released too early is read as garbage or crashes the test. Under
// AddressSanitizer (sanitize.*) malloc is ASan's, which has no M_PERTURB but
// reports the read of a freed table itself.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MFAL_TEST_UNDER_ASAN
#endif
#endif
TEST(ModelStep, ModelTablesLiveUntilTheNextPrepareAndThroughDestroy) {
#ifndef MFAL_TEST_UNDER_ASAN
  ASSERT_EQ(mallopt(M_PERTURB, 0xa5), 1);
#endif
  const auto dir = test::scratch_dir("model-step-lifetimes");
  const auto record = dir / "record.txt";
  const Campaign c = flat_campaign({{"record", record.string()}});
  auto proposer = make_proposer(c, c.methods[0], kUnitBox, fixtures(), 3);
  for (size_t n = 5; n <= 7; ++n) proposer->propose(bowl_data(n), static_cast<int>(n - 4), 17 + n);
  proposer.reset();
  mallopt(M_PERTURB, 0);
  EXPECT_EQ(test::read_text(record), "prepare 5\nprepare 6\ndestroy 7\n");
}

}  // namespace
}  // namespace mfal::campaign
