// The campaign loader: schema errors name the JSON pointer, every default is
// filled in, the rules a schema cannot say are enforced, and System resolves
// (or refuses) ids and parameters against the real plugins.
#include "campaign/campaign.hpp"
#include "campaign/system.hpp"
#include "common/errors.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

#include <set>

namespace mfal::campaign {
namespace {

using nlohmann::json;

json minimal() {
  return json::parse(R"J({"system": {"levels": ["forrester-low", "forrester-high"],
                                    "specification": {"formula": "always (y >= 0)"}}})J");
}

// The message of the InputError parse_campaign throws for `doc`.
std::string error_of(const json &doc) {
  try {
    parse_campaign(doc, "/tmp/c.json");
  } catch (const InputError &e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << doc.dump();
  return "";
}

TEST(CampaignLoader, DefaultsAreFilledIn) {
  const Campaign c = parse_campaign(minimal(), "/tmp/my-campaign.json");
  EXPECT_EQ(c.name, "my-campaign");
  EXPECT_EQ(c.experiment, "my-campaign");
  ASSERT_EQ(c.methods.size(), 1u);
  EXPECT_EQ(c.methods[0].kind, MethodKind::mfbo);
  EXPECT_EQ(c.methods[0].label, "MF-BO");
  EXPECT_EQ(c.methods[0].acquisition, "entropy-search");
  EXPECT_EQ(c.model.type, ModelType::whole);
  EXPECT_EQ(c.model.kernel, model::KernelType::Rbf);
  EXPECT_EQ(c.model.refit_every, 1);
  EXPECT_EQ(c.model.fit, HyperparameterFit::map);
  EXPECT_EQ(to_json(c).at("model").at("fit"), "map");
  EXPECT_EQ(c.initial.points, (std::vector<int>{6, 3}));
  EXPECT_TRUE(c.initial.nested);
  EXPECT_EQ(c.initial.design, InitialDesign::lhs);
  EXPECT_EQ(c.budget.iterations, 30);
  EXPECT_FALSE(c.budget.cost.has_value());
  EXPECT_EQ(c.seeds, (std::vector<uint64_t>{0}));
  EXPECT_EQ(c.confirm, ConfirmWhen::end);
  EXPECT_FALSE(c.confirm_limit.has_value());
  EXPECT_EQ(c.output, std::filesystem::path("results/my-campaign"));
  EXPECT_EQ(c.specification.id, "stl");
  EXPECT_EQ(c.specification.config.at("formula"), "always (y >= 0)");
  EXPECT_FALSE(c.controller.has_value());
}

TEST(CampaignLoader, RefitWhenMovedDefaultsAndHash) {
  EXPECT_EQ(parse_campaign(minimal(), "c.json").model.refit, RefitPolicy::always);
  EXPECT_FALSE(to_json(parse_campaign(minimal(), "c.json")).at("model").contains("refit"));  // run hashes unchanged
  json doc = minimal();
  doc["model"] = {{"refit", "when-moved"}};
  const Campaign c = parse_campaign(doc, "c.json");
  EXPECT_EQ(c.model.refit, RefitPolicy::when_moved);
  EXPECT_EQ(c.model.refit_every, 10);
  EXPECT_EQ(c.model.refit_gain, 0.5);
  EXPECT_EQ(to_json(c).at("model").at("refit"), "when-moved");
  doc["model"] = {{"refit", "when-moved"}, {"refit_every", 3}, {"refit_gain", 2.0}};
  const Campaign d = parse_campaign(doc, "c.json");
  EXPECT_EQ(d.model.refit_every, 3);
  EXPECT_EQ(d.model.refit_gain, 2.0);
  doc["model"] = {{"refit", "sometimes"}};
  EXPECT_THROW(parse_campaign(doc, "c.json"), InputError);
}

// Method names and confirm modes become enums at the parser and the same
// strings come back in the summary (to_json).
TEST(CampaignLoader, MethodsAndConfirmModesRoundTripThroughTheirEnums) {
  const std::vector<std::pair<std::string, MethodKind>> methods{
      {"mfbo", MethodKind::mfbo}, {"bo", MethodKind::bo}, {"random", MethodKind::random}};
  const std::vector<std::pair<std::string, ConfirmWhen>> confirms{
      {"end", ConfirmWhen::end}, {"immediately", ConfirmWhen::immediately}, {"never", ConfirmWhen::never}};
  for (const auto &[name, kind] : methods)
    for (const auto &[when, confirm] : confirms) {
      json doc = minimal();
      doc["method"] = {{"name", name}};
      doc["confirm"] = when;
      const Campaign c = parse_campaign(doc, "c.json");
      EXPECT_EQ(c.methods[0].kind, kind) << name;
      EXPECT_EQ(c.confirm, confirm) << when;
      EXPECT_EQ(to_json(c.methods[0]).at("name"), name);
      EXPECT_EQ(to_json(c).at("confirm"), when);
    }
}

// So do the model's type and kernel and the initial design, and every
// counterexample status has its own string.
TEST(CampaignLoader, ModelAndDesignRoundTripThroughTheirEnums) {
  for (const bool other : {false, true}) {
    json doc = minimal();
    doc["model"] = {{"type", other ? "per-predicate" : "whole"}, {"kernel", other ? "matern52" : "rbf"},
                    {"level_scale", other ? "linear" : "constant"}};
    doc["initial"] = {{"design", other ? "uniform" : "lhs"}};
    const Campaign c = parse_campaign(doc, "c.json");
    EXPECT_EQ(c.model.type, other ? ModelType::per_predicate : ModelType::whole);
    EXPECT_EQ(c.model.kernel, other ? model::KernelType::Matern52 : model::KernelType::Rbf);
    EXPECT_EQ(c.model.level_scale, other ? model::LevelScaleSetting::linear : model::LevelScaleSetting::constant);
    EXPECT_EQ(c.initial.design, other ? InitialDesign::uniform : InitialDesign::lhs);
    const json j = to_json(c);
    EXPECT_EQ(j.at("model").at("type"), doc["model"]["type"]);
    EXPECT_EQ(j.at("model").at("kernel"), doc["model"]["kernel"]);
    // The constant scale is not written, so the run hashes of campaigns without the key stay as they were.
    EXPECT_EQ(j.at("model").contains("level_scale"), other);
    if (other) EXPECT_EQ(j.at("model").at("level_scale"), "linear");
    EXPECT_EQ(j.at("initial").at("design"), doc["initial"]["design"]);
  }
  std::set<std::string> names;
  for (CounterexampleStatus s : {CounterexampleStatus::top_level, CounterexampleStatus::confirmed,
                                 CounterexampleStatus::refuted, CounterexampleStatus::duplicate,
                                 CounterexampleStatus::unconfirmed, CounterexampleStatus::prefix})
    names.insert(to_string(s));
  EXPECT_EQ(names, (std::set<std::string>{"top-level", "confirmed", "refuted", "duplicate", "unconfirmed", "prefix"}));
}

// The level cut's three values round-trip (none is not written); a cut
// with the scale chosen per refit is refused at its pointer.
TEST(CampaignLoader, LevelCutRoundTripsAndRefusesAutoScale) {
  for (const auto &[name, cut] : std::vector<std::pair<std::string, model::LevelCut>>{
           {"none", model::LevelCut::none}, {"sign", model::LevelCut::sign}, {"calibrated", model::LevelCut::calibrated}}) {
    json doc = minimal();
    doc["model"] = {{"level_cut", name}};
    const Campaign c = parse_campaign(doc, "c.json");
    EXPECT_EQ(c.model.level_cut, cut) << name;
    const json j = to_json(c);
    EXPECT_EQ(j.at("model").contains("level_cut"), cut != model::LevelCut::none) << name;
    if (cut != model::LevelCut::none) EXPECT_EQ(j.at("model").at("level_cut"), name);
    doc["model"]["level_scale"] = "auto";
    if (cut != model::LevelCut::none)
      EXPECT_NE(error_of(doc).find("/model/level_cut: \"" + name + "\" needs a fixed level_scale"), std::string::npos)
          << error_of(doc);
  }
  json doc = minimal();
  doc["model"] = {{"level_cut", "vote"}};
  EXPECT_NE(error_of(doc).find("/model/level_cut"), std::string::npos) << error_of(doc);
}

TEST(CampaignLoader, ThreeLevelDefaultDesignHalvesUpwards) {
  json doc = minimal();
  doc["system"]["levels"] = {"a", "b", "c"};
  doc["seeds"] = 4;
  const Campaign c = parse_campaign(doc, "x.json");
  EXPECT_EQ(c.initial.points, (std::vector<int>{12, 6, 3}));
  EXPECT_EQ(c.seeds, (std::vector<uint64_t>{0, 1, 2, 3}));
}

TEST(CampaignLoader, UnknownKeysNameTheirPointer) {
  json doc = minimal();
  doc["system"]["bogus"] = 1;
  EXPECT_NE(error_of(doc).find("/tmp/c.json: /system/bogus: unknown property"), std::string::npos) << error_of(doc);
  doc = minimal();
  doc["method"] = {{"name", "mfbo"}, {"optimiser", {}}};
  EXPECT_NE(error_of(doc).find("/method/optimiser"), std::string::npos) << error_of(doc);
  doc = minimal();
  doc["system"]["levels"][1] = {{"simulator", "forrester-high"}, {"costs", 3}};
  EXPECT_NE(error_of(doc).find("/system/levels/1/costs"), std::string::npos) << error_of(doc);
}

TEST(CampaignLoader, BadValuesNameTheirPointer) {
  json doc = minimal();
  doc["budget"] = {{"iterations", "ten"}};
  EXPECT_NE(error_of(doc).find("/budget/iterations"), std::string::npos) << error_of(doc);
  doc = minimal();
  doc["method"] = {{"name", "annealing"}};
  EXPECT_NE(error_of(doc).find("/method/name"), std::string::npos) << error_of(doc);
  doc = minimal();
  doc["model"] = {{"fit", "bayes"}};
  EXPECT_NE(error_of(doc).find("/model/fit"), std::string::npos) << error_of(doc);
  doc["model"] = {{"fit", "ml"}};
  EXPECT_EQ(parse_campaign(doc, "c.json").model.fit, HyperparameterFit::maximum_likelihood);
  EXPECT_EQ(to_json(parse_campaign(doc, "c.json")).at("model").at("fit"), "ml");
  doc = minimal();
  doc["model"] = {{"level_scale", "quadratic"}};
  EXPECT_NE(error_of(doc).find("/model/level_scale"), std::string::npos) << error_of(doc);
  doc["model"] = {{"level_scale", "auto"}};
  EXPECT_EQ(parse_campaign(doc, "c.json").model.level_scale, model::LevelScaleSetting::automatic);
  EXPECT_EQ(to_json(parse_campaign(doc, "c.json")).at("model").at("level_scale"), "auto");
  doc = minimal();
  doc["confirm"] = "later";
  EXPECT_NE(error_of(doc).find("/confirm"), std::string::npos) << error_of(doc);
  doc = minimal();
  doc["confirm_limit"] = -1;
  EXPECT_NE(error_of(doc).find("/confirm_limit"), std::string::npos) << error_of(doc);
  doc = minimal();
  doc["confirm_limit"] = 3;
  EXPECT_EQ(*parse_campaign(doc, "c.json").confirm_limit, 3u);
  doc = minimal();
  doc["system"].erase("specification");
  EXPECT_NE(error_of(doc).find("/system"), std::string::npos) << error_of(doc);
  EXPECT_NE(error_of(doc).find("specification"), std::string::npos) << error_of(doc);
}

TEST(CampaignLoader, RulesBeyondTheSchema) {
  json doc = minimal();
  doc["initial"] = {{"points", {4, 2, 1}}};
  EXPECT_NE(error_of(doc).find("/initial/points: expected one count per level (2)"), std::string::npos);
  doc["initial"] = {{"points", {2, 4}}};
  EXPECT_NE(error_of(doc).find("/initial/points/1"), std::string::npos);
  doc["initial"] = {{"points", {2, 4}}, {"nested", false}};
  EXPECT_NO_THROW(parse_campaign(doc, "x.json"));
  doc = minimal();
  doc["methods"] = {{{"name", "bo"}}, {{"name", "bo"}}};
  EXPECT_NE(error_of(doc).find("/methods/1/label"), std::string::npos);
  doc["method"] = {{"name", "bo"}};
  EXPECT_NE(error_of(doc).find("either 'method' or 'methods'"), std::string::npos);
  doc = minimal();
  doc["seeds"] = {1, 2, 1};
  EXPECT_NE(error_of(doc).find("/seeds/2"), std::string::npos);
  doc = minimal();
  doc["space"] = {{"params", {{"x", {{"lower", 0.5}, {"upper", 0.2}}}}}};
  EXPECT_NE(error_of(doc).find("/space/params/x"), std::string::npos);
}

// Relative paths start from the campaign file's folder, or from the working
// directory when the campaign is data with no file; absolute ones stay.
TEST(CampaignLoader, PathsResolveFromTheCampaignsFolder) {
  json doc = minimal();
  doc["plugins"] = {"plugins/../mine", "/opt/theirs"};
  const Campaign in_file = parse_campaign(doc, "/data/study/c.json");
  ASSERT_EQ(in_file.plugin_folders.size(), 2u);
  EXPECT_EQ(in_file.plugin_folders[0], std::filesystem::path("/data/study/mine"));
  EXPECT_EQ(in_file.plugin_folders[1], std::filesystem::path("/opt/theirs"));
  EXPECT_EQ(campaign_path(in_file, "policy.json"), std::filesystem::path("/data/study/policy.json"));
  const Campaign as_data = parse_campaign(doc, "");
  EXPECT_EQ(as_data.plugin_folders[0], (std::filesystem::current_path() / "mine").lexically_normal());
  EXPECT_EQ(campaign_path(as_data, "p/policy.json"), std::filesystem::current_path() / "p" / "policy.json");
  EXPECT_EQ(campaign_path(as_data, "/abs/policy.json"), std::filesystem::path("/abs/policy.json"));
}

TEST(CampaignLoader, EveryShippedCampaignLoads) {
  std::vector<std::filesystem::path> files{test::campaign_file("default.json")};
  for (const char *folder : {"paper", "test", "family", "sparse"})
    for (const auto &e : std::filesystem::directory_iterator(test::campaign_file(folder)))
      if (e.path().extension() == ".json") files.push_back(e.path());
  EXPECT_GE(files.size(), 15u);
  for (const auto &f : files) EXPECT_NO_THROW(load_campaign(f)) << f;
}

TEST(CampaignSystem, ResolvesTheSpaceFromTheSimulator) {
  json doc = minimal();
  const Campaign c = parse_campaign(doc, "x.json");
  System s(c, test::registry());
  EXPECT_EQ(s.num_levels(), 2u);
  EXPECT_EQ(s.space().names, (std::vector<std::string>{"x"}));
  EXPECT_EQ(s.space().lower, (std::vector<double>{0.0}));
  EXPECT_EQ(s.space().upper, (std::vector<double>{1.0}));
  EXPECT_EQ(s.costs(), (std::vector<double>{1.0, 5.0}));
  // Forrester high fidelity: f(x) = (6x - 2)^2 sin(12x - 4).
  for (double x : {0.1, 0.5, 0.757}) {
    const auto r = s.evaluate({x}, 1, 0);
    EXPECT_DOUBLE_EQ(r.robustness, std::pow(6 * x - 2, 2) * std::sin(12 * x - 4));
    EXPECT_EQ(r.cost, 5.0);
    EXPECT_EQ(r.steps, 1u);
  }
}

TEST(CampaignSystem, SubsetSearchedAndRestFixed) {
  json doc = json::parse(R"J({"system": {"levels": ["currin-low", "currin-high"],
                                        "specification": {"formula": "always (y >= 4)"}},
                             "space": {"params": {"x2": {"upper": 0.5}}, "fixed": {"x1": 0.25}}})J");
  System s(parse_campaign(doc, "x.json"), test::registry());
  EXPECT_EQ(s.space().names, (std::vector<std::string>{"x2"}));
  EXPECT_EQ(s.space().upper, (std::vector<double>{0.5}));
  EXPECT_EQ(s.space().full({0.4}), (std::vector<double>{0.25, 0.4}));
  Trace t;
  s.evaluate({0.4}, 1, 0, &t);
  EXPECT_EQ(t.params, (std::vector<double>{0.25, 0.4}));
  EXPECT_THROW(s.evaluate({0.7}, 1, 0), InputError);  // outside the narrowed box
  EXPECT_THROW(s.evaluate({0.4}, 2, 0), InputError);  // no such level
}

TEST(CampaignSystem, ResolutionErrorsNameThePointer) {
  auto message = [](const json &doc) {
    try {
      System(parse_campaign(doc, "c.json"), test::registry());
    } catch (const InputError &e) {
      return std::string(e.what());
    }
    return std::string();
  };
  json doc = minimal();
  doc["system"]["levels"][0] = "no-such-simulator";
  EXPECT_NE(message(doc).find("c.json: /system/levels/0: "), std::string::npos) << message(doc);
  doc = minimal();
  doc["system"]["levels"] = {"forrester-high", "forrester-low"};
  EXPECT_NE(message(doc).find("lowest fidelity first"), std::string::npos) << message(doc);
  doc = minimal();
  doc["space"] = {{"params", {{"zz", json::object()}}}};
  EXPECT_NE(message(doc).find("/space/params/zz: unknown parameter 'zz'"), std::string::npos) << message(doc);
  doc = minimal();
  doc["system"]["levels"] = {"forrester-low", "currin-high"};
  EXPECT_NE(message(doc).find("/system/levels/1"), std::string::npos) << message(doc);
}

}  // namespace
}  // namespace mfal::campaign
