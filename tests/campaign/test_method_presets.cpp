// A method's own design and confirmation rule, and "method": "falsify" (the
// recommended configuration, campaign/falsify.hpp): what they expand to,
// what the engine runs with, that written keys override them, that run
// hashes of methods without them are unchanged, and that bad values name
// their pointer.
#include "campaign/campaign.hpp"
#include "campaign/engine.hpp"
#include "campaign/falsify.hpp"
#include "common/errors.hpp"

#include <gtest/gtest.h>

namespace mfal::campaign {
namespace {

using nlohmann::json;

json two_level_campaign() {
  return json::parse(R"J({"system": {"levels": ["forrester-low", "forrester-high"],
                                    "specification": {"formula": "always (y >= 0)"}},
                          "initial": {"points": [6, 3]}, "confirm": "immediately"})J");
}

EngineConfig config_of(const Campaign &c, size_t method, double top_cost = 5.0) {
  return engine_config(c, c.methods.at(method), 0, {0.0}, {1.0}, {1.0, top_cost});
}

TEST(MethodPresets, AMethodsOwnDesignAndConfirmationRule) {
  json doc = two_level_campaign();
  doc["methods"] = json::array({json{{"label", "shared"}},
                                json{{"label", "own"}, {"initial_points", {4, 0}}, {"confirm", "never"}}});
  const Campaign c = parse_campaign(doc, "m.json");
  EXPECT_EQ(config_of(c, 0).initial.points, (std::vector<int>{6, 3}));
  EXPECT_EQ(config_of(c, 0).confirm, ConfirmWhen::immediately);
  EXPECT_EQ(config_of(c, 1).initial.points, (std::vector<int>{4, 0}));
  EXPECT_EQ(config_of(c, 1).confirm, ConfirmWhen::never);
  EXPECT_EQ(config_of(c, 0).budget.iterations, BudgetSpec{}.iterations);
  // A method without them hashes as before they existed; one with them differs.
  json plain = two_level_campaign();
  plain["method"] = json{{"label", "shared"}};
  const Campaign p = parse_campaign(plain, "m.json");
  EXPECT_EQ(run_hash(c, c.methods[0], 3), run_hash(p, p.methods[0], 3));
  EXPECT_FALSE(run_inputs(p, p.methods[0], 3).at("method").contains("initial_points"));
  EXPECT_NE(run_hash(c, c.methods[1], 3), run_hash(p, p.methods[0], 3));
}

TEST(MethodPresets, AMethodsOwnIterationCap) {
  json doc = two_level_campaign();
  doc["budget"] = {{"iterations", 25}, {"total_cost", 300}};
  doc["methods"] = json::array({json{{"label", "campaign's"}}, json{{"label", "own"}, {"iterations", 60}},
                                json{{"name", "falsify"}, {"iterations", 7}}, json{{"name", "falsify"}, {"label", "f"}}});
  const Campaign c = parse_campaign(doc, "m.json");
  EXPECT_EQ(config_of(c, 0).budget.iterations, 25);
  EXPECT_EQ(config_of(c, 1).budget.iterations, 60);
  EXPECT_EQ(config_of(c, 2).budget.iterations, 7);   // written beside the name: it wins
  EXPECT_EQ(config_of(c, 3).budget.iterations, 25);  // the campaign's cap: it wins over the preset's
  EXPECT_NE(run_hash(c, c.methods[1], 3), run_hash(c, c.methods[0], 3));
  doc["budget"].erase("iterations");
  const Campaign u = parse_campaign(doc, "m.json");
  EXPECT_EQ(config_of(u, 3).budget.iterations, 301);  // the preset's: 300 runs of the cheapest level, + 1
  EXPECT_NE(run_hash(u, u.methods[3], 3), run_hash(c, c.methods[3], 3));
}

TEST(MethodPresets, FalsifyInOneLine) {
  json doc = two_level_campaign();
  doc["method"] = "falsify";
  doc["confirm"] = "end";  // the preset's own rule wins over the campaign's
  const Campaign c = parse_campaign(doc, "f.json");
  const MethodSpec &m = c.methods.at(0);
  EXPECT_EQ(m.preset, MethodPreset::falsify);
  EXPECT_EQ(m.kind, MethodKind::mfbo);
  EXPECT_EQ(m.label, "falsify");
  EXPECT_EQ(m.acquisition, "failure-search");
  const EngineConfig e = config_of(c, 0, 7.0);
  EXPECT_EQ(e.initial.points, (std::vector<int>{kFalsifyCheapPoints, 0}));
  EXPECT_EQ(e.confirm, ConfirmWhen::immediately);
  ASSERT_TRUE(e.budget.total_cost);
  EXPECT_EQ(*e.budget.total_cost, kFalsifyTopRuns * 7.0);  // the campaign gives no total cost
  // The cap is what the total cost pays for on the cheapest level (cost 1):
  // it never binds before the total cost, at any cost ratio.
  EXPECT_EQ(e.budget.iterations, static_cast<int>(kFalsifyTopRuns * 7.0) + 1);
  EXPECT_EQ(config_of(c, 0, 10.0).budget.iterations, static_cast<int>(kFalsifyTopRuns * 10.0) + 1);
  EXPECT_EQ(config_of(c, 0, 100.0).budget.iterations, kFalsifyMaxIterations);  // 3001: the ceiling
  json given = doc;
  given["budget"] = {{"total_cost", 90}};
  const Campaign g = parse_campaign(given, "f.json");
  EXPECT_EQ(engine_config(g, g.methods[0], 0, {0.0}, {1.0}, {0.5, 30.0}).budget.iterations, 181);  // 90 / 0.5 + 1
  // The same as {"name": "falsify"}; a campaign's budget and written keys win.
  doc["method"] = {{"name", "falsify"}, {"initial_points", {8, 0}}, {"label", "mine"},
                   {"acquisition_config", {{"phase", "coverage"}}}};
  doc["budget"] = {{"total_cost", 120}, {"iterations", 40}};
  const Campaign o = parse_campaign(doc, "f.json");
  const EngineConfig eo = config_of(o, 0);
  EXPECT_EQ(eo.initial.points, (std::vector<int>{8, 0}));
  EXPECT_EQ(*eo.budget.total_cost, 120.0);
  EXPECT_EQ(eo.budget.iterations, 40);
  EXPECT_EQ(o.methods[0].label, "mine");
  EXPECT_EQ(o.methods[0].acquisition_config.at("phase"), "coverage");
  EXPECT_EQ(o.methods[0].acquisition_config.at("skip_refuted"), true);  // the preset's key stays
  json other = doc;
  other["method"] = "falsify";
  EXPECT_EQ(parse_campaign(other, "f.json").methods[0].acquisition_config,
            (json{{"skip_refuted", true}, {"phase", "auto"}, {"probe_lead", true}, {"explore_share", 0.25}}));
  other["method"] = {{"name", "falsify"}, {"acquisition", "ei"}};  // another acquisition: none of the preset's keys
  EXPECT_TRUE(parse_campaign(other, "f.json").methods[0].acquisition_config.empty());
  other["method"] = {{"name", "falsify"}, {"acquisition_config", {{"skip_refuted", false}}}};
  EXPECT_EQ(parse_campaign(other, "f.json").methods[0].acquisition_config.at("skip_refuted"), false);
  // One level: BO, no design point.
  json one = two_level_campaign();
  one["system"]["levels"] = {"forrester-high"};
  one["initial"] = {{"points", {3}}};
  one["method"] = "falsify";
  const Campaign b = parse_campaign(one, "b.json");
  EXPECT_EQ(b.methods[0].kind, MethodKind::bo);
  EXPECT_EQ(engine_config(b, b.methods[0], 0, {0.0}, {1.0}, {5.0}).initial.points, (std::vector<int>{0}));
}

TEST(MethodPresets, BadValuesNameTheirPointer) {
  auto error_of = [](const json &doc) -> std::string {
    try {
      parse_campaign(doc, "/tmp/c.json");
    } catch (const InputError &e) {
      return e.what();
    }
    return "";
  };
  json doc = two_level_campaign();
  doc["methods"] = json::array({json::object(), json{{"label", "b"}, {"initial_points", {4, 0, 1}}}});
  EXPECT_NE(error_of(doc).find("/methods/1/initial_points"), std::string::npos) << error_of(doc);
  doc["methods"] = json::array({json{{"initial_points", {2, 3}}}});
  EXPECT_NE(error_of(doc).find("/methods/0/initial_points/1"), std::string::npos) << error_of(doc);
  doc["methods"] = json::array({json{{"confirm", "later"}}});
  EXPECT_NE(error_of(doc).find("/methods/0/confirm"), std::string::npos) << error_of(doc);
  doc["methods"] = json::array({json{{"iterations", -1}}});
  EXPECT_NE(error_of(doc).find("/methods/0/iterations"), std::string::npos) << error_of(doc);
  doc.erase("methods");
  doc["method"] = "falsifyy";
  EXPECT_NE(error_of(doc).find("/method"), std::string::npos) << error_of(doc);
}

}  // namespace
}  // namespace mfal::campaign
