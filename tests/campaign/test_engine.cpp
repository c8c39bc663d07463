// The engine: the initial design, the order of requests, confirmations,
// budgets, and purity (a run resumed from any prefix of its evaluations
// makes the same decisions as the uninterrupted one), with real plugins.
#include "campaign/engine.hpp"
#include "campaign/model_step.hpp"
#include "campaign/results.hpp"
#include "campaign/system.hpp"
#include "campaign/tree_surrogate.hpp"
#include "common/errors.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <optional>
#include <set>

namespace mfal::campaign {
namespace {

using nlohmann::json;

EngineConfig config(MethodKind method, std::vector<int> points, bool nested = true) {
  EngineConfig c;
  c.method = method;
  c.seed = 11;
  c.lower = {0.0, -2.0, 10.0};
  c.upper = {1.0, 2.0, 20.0};
  c.costs = {1.0, 5.0};
  c.initial.points = std::move(points);
  c.initial.nested = nested;
  c.budget.iterations = 6;
  return c;
}

TEST(InitialDesign, LatinHypercubeHitsEveryStratumOnce) {
  const auto cfg = config(MethodKind::bo, {0, 8});
  const auto design = initial_design(cfg);
  ASSERT_EQ(design.size(), 8u);
  for (size_t k = 0; k < 3; ++k) {
    std::set<int> strata;
    for (const auto &[level, x] : design) {
      EXPECT_EQ(level, 1u);
      const double t = (x[k] - cfg.lower[k]) / (cfg.upper[k] - cfg.lower[k]);
      ASSERT_GE(t, 0.0);
      ASSERT_LT(t, 1.0);
      strata.insert(static_cast<int>(t * 8));
    }
    EXPECT_EQ(strata.size(), 8u) << "dimension " << k;
  }
}

TEST(InitialDesign, NestedTopPointsAreLowPoints) {
  const auto design = initial_design(config(MethodKind::mfbo, {6, 3}));
  ASSERT_EQ(design.size(), 9u);
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(design[i].first, 0u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(design[6 + i].first, 1u);
    EXPECT_EQ(design[6 + i].second, design[i].second);
  }
  const auto apart = initial_design(config(MethodKind::mfbo, {6, 3}, false));
  EXPECT_NE(apart[6].second, apart[0].second);
  // Another seed, another design; the same seed, the same bits.
  auto other = config(MethodKind::mfbo, {6, 3});
  other.seed = 12;
  EXPECT_NE(initial_design(other)[0].second, design[0].second);
  EXPECT_EQ(initial_design(config(MethodKind::mfbo, {6, 3})), design);
}

// Proposes scripted points (a test double for the BO step), recording the
// data it was shown.
class Scripted final : public Proposer {
 public:
  explicit Scripted(std::vector<std::pair<uint32_t, double>> script) : script_(std::move(script)) {}
  Proposal propose(const Observations &data, int iteration, uint64_t) override {
    seen.push_back(data.size());
    const auto &[level, x0] = script_.at(static_cast<size_t>(iteration - 1));
    return {{x0, 0.0, 15.0}, level, 0.0, 0.0};
  }
  std::vector<size_t> seen;

 private:
  std::vector<std::pair<uint32_t, double>> script_;
};

// Robustness = x[0] - 0.5: counterexamples are the points with x[0] < 0.5.
EvalResult fake_eval(const Request &r, double cost) { return {r.x[0] - 0.5, {r.x[0] - 0.5}, 1, cost, 0.0}; }

std::vector<Evaluation> drive(Engine &e, const EngineConfig &cfg) {
  while (auto r = e.ask()) e.tell(*r, fake_eval(*r, cfg.costs.at(r->level)));
  return e.evaluations();
}

// Proposes x0 = 0.9 on level 0, except that it throws on iteration 2.
class FailsOnce final : public Proposer {
 public:
  Proposal propose(const Observations &, int iteration, uint64_t) override {
    if (iteration == 2) throw RuntimeError("the acquisition returned NaN (at model level 0, x = [0.25])");
    return {{0.9, 0.0, 15.0}, 0, 0.0, 0.0};
  }
};

// A proposer that throws costs its iteration only: that iteration evaluates
// the random method's point for it on the top level, with the reason on the
// request; the search goes on; a resume from the journal repeats it.
TEST(Engine, FailedProposalFallsBackToTheRandomPointOfItsIteration) {
  auto cfg = config(MethodKind::mfbo, {2, 1});
  cfg.budget.iterations = 3;
  cfg.confirm = ConfirmWhen::never;
  Engine e(cfg, std::make_unique<FailsOnce>());
  const auto evals = drive(e, cfg);
  auto random_cfg = cfg;
  random_cfg.method = MethodKind::random;
  Engine random(random_cfg, nullptr);
  std::vector<Request> random_search;
  for (const auto &ev : drive(random, random_cfg))
    if (ev.request.phase == Phase::search) random_search.push_back(ev.request);
  ASSERT_EQ(evals.size(), 6u);  // 3 initial + 3 search: none lost
  ASSERT_EQ(random_search.size(), 3u);
  const Request &failed = evals[4].request;
  EXPECT_EQ(failed.iteration, 2);
  EXPECT_EQ(failed.proposal_failure, "the acquisition returned NaN (at model level 0, x = [0.25])");
  EXPECT_EQ(failed.level, 1u);
  EXPECT_EQ(failed.x, random_search[1].x);
  for (size_t i : {3u, 5u}) {
    EXPECT_TRUE(evals[i].request.proposal_failure.empty());
    EXPECT_EQ(evals[i].request.x[0], 0.9);
    EXPECT_EQ(evals[i].request.level, 0u);
  }
  // The journal keeps the reason; read back, it is the same request.
  const Evaluation back = evaluation_from_json(to_json(evals[4]));
  EXPECT_EQ(back.request.proposal_failure, failed.proposal_failure);
  EXPECT_FALSE(to_json(evals[3]).contains("proposal_failure"));
  Engine resumed(cfg, std::make_unique<FailsOnce>());
  for (size_t i = 0; i < 4; ++i) resumed.tell(evals[i].request, evals[i].result);
  const auto again = resumed.ask();
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->x, failed.x);
  EXPECT_EQ(again->proposal_failure, failed.proposal_failure);
}

TEST(Engine, ConfirmsLowerLevelCounterexamplesAtTheEnd) {
  auto cfg = config(MethodKind::mfbo, {0, 0});
  cfg.budget.iterations = 3;
  Engine e(cfg, std::make_unique<Scripted>(std::vector<std::pair<uint32_t, double>>{{0, 0.1}, {0, 0.9}, {0, 0.3}}));
  const auto evals = drive(e, cfg);
  ASSERT_EQ(evals.size(), 5u);
  EXPECT_EQ(evals[3].request.phase, Phase::confirm);
  EXPECT_EQ(evals[3].request.level, 1u);
  EXPECT_EQ(*evals[3].request.confirms, 0u);
  EXPECT_EQ(evals[3].request.x, evals[0].request.x);
  EXPECT_EQ(*evals[4].request.confirms, 2u);
  EXPECT_DOUBLE_EQ(e.search_cost(), 3.0);  // confirmations are not search cost
}

// Lower-level counterexamples at x0 0.3 (-0.2), 0.1 (-0.4), 0.105 (-0.395,
// within distinct_tolerance 0.01 of 0.1), 0.2 (-0.3) and a non-negative one:
// confirmed most negative first, each distinct point once, at most
// confirm_limit times.
std::vector<Evaluation> confirmations(std::optional<size_t> limit) {
  auto cfg = config(MethodKind::mfbo, {0, 0});
  cfg.budget.iterations = 5;
  cfg.confirm_limit = limit;
  Engine e(cfg, std::make_unique<Scripted>(
                    std::vector<std::pair<uint32_t, double>>{{0, 0.3}, {0, 0.1}, {0, 0.105}, {0, 0.2}, {0, 0.9}}));
  std::vector<Evaluation> out;
  for (const auto &ev : drive(e, cfg))
    if (ev.request.phase == Phase::confirm) out.push_back(ev);
  return out;
}

TEST(Engine, ConfirmsDistinctCounterexamplesMostNegativeFirst) {
  const auto all = confirmations(std::nullopt);
  ASSERT_EQ(all.size(), 3u) << "0.105 duplicates 0.1 and must not be confirmed again";
  EXPECT_EQ(*all[0].request.confirms, 1u);  // 0.1, robustness -0.4
  EXPECT_EQ(*all[1].request.confirms, 3u);  // 0.2, -0.3
  EXPECT_EQ(*all[2].request.confirms, 0u);  // 0.3, -0.2
  for (const auto &c : all) EXPECT_EQ(c.request.level, 1u);
  const auto capped = confirmations(2);
  ASSERT_EQ(capped.size(), 2u);
  EXPECT_EQ(*capped[0].request.confirms, 1u);
  EXPECT_EQ(*capped[1].request.confirms, 3u);
  EXPECT_TRUE(confirmations(0).empty());
}

// counterexamples.json's statuses for the run above: 0.105 is a duplicate of
// 0.1 and shares its confirmation; the cap leaves 0.3 unconfirmed.
TEST(Engine, ResultsNameTheDuplicateAndWhatItDuplicates) {
  for (std::optional<size_t> limit : {std::optional<size_t>{}, std::optional<size_t>{2}}) {
    auto cfg = config(MethodKind::mfbo, {0, 0});
    cfg.budget.iterations = 5;
    cfg.confirm_limit = limit;
    Engine e(cfg, std::make_unique<Scripted>(
                      std::vector<std::pair<uint32_t, double>>{{0, 0.3}, {0, 0.1}, {0, 0.105}, {0, 0.2}, {0, 0.9}}));
    CampaignRecord rec;
    rec.campaign.distinct_tolerance = cfg.distinct_tolerance;
    rec.campaign.confirm_limit = limit;
    rec.system.lower = cfg.lower;
    rec.system.upper = cfg.upper;
    rec.system.costs = cfg.costs;
    const RunRecord run{"MF-BO", MethodKind::mfbo, cfg.seed, drive(e, cfg)};
    const auto cx = counterexamples(run, rec);
    ASSERT_EQ(cx.size(), 4u);
    std::map<size_t, const Counterexample *> by_index;
    for (const auto &c : cx) by_index[c.index] = &c;
    EXPECT_EQ(by_index.at(1)->status, CounterexampleStatus::confirmed);
    EXPECT_EQ(by_index.at(2)->status, CounterexampleStatus::duplicate);
    ASSERT_TRUE(by_index.at(2)->duplicate_of.has_value());
    EXPECT_EQ(*by_index.at(2)->duplicate_of, 1u);
    EXPECT_EQ(by_index.at(2)->confirmation, by_index.at(1)->confirmation);
    EXPECT_EQ(by_index.at(3)->status, CounterexampleStatus::confirmed);
    EXPECT_EQ(by_index.at(0)->status, limit ? CounterexampleStatus::unconfirmed : CounterexampleStatus::confirmed);
  }
}

TEST(Engine, ConfirmsImmediatelyAndShowsTheModelTheResult) {
  auto cfg = config(MethodKind::mfbo, {0, 0});
  cfg.budget.iterations = 3;
  cfg.confirm = ConfirmWhen::immediately;
  auto proposer = std::make_unique<Scripted>(std::vector<std::pair<uint32_t, double>>{{0, 0.1}, {0, 0.9}, {1, 0.3}});
  Scripted *p = proposer.get();
  Engine e(cfg, std::move(proposer));
  const auto evals = drive(e, cfg);
  ASSERT_EQ(evals.size(), 4u);
  EXPECT_EQ(evals[1].request.phase, Phase::confirm);
  EXPECT_EQ(p->seen, (std::vector<size_t>{0, 2, 3}));
  // A top-level counterexample needs no confirmation.
  EXPECT_EQ(evals[3].request.level, 1u);
  EXPECT_EQ(evals[3].request.phase, Phase::search);
}

TEST(Engine, NeverConfirmAndCostBudget) {
  auto cfg = config(MethodKind::mfbo, {2, 1});
  cfg.confirm = ConfirmWhen::never;
  cfg.budget.iterations = 100;
  cfg.budget.cost = 17.0;  // design 2 + 5 = 7; then 0.1 at 1, 0.2 at 5 -> 13, 0.3 at 1 -> 14, next 5 would be 19
  Engine e(cfg, std::make_unique<Scripted>(std::vector<std::pair<uint32_t, double>>{
                    {0, 0.1}, {1, 0.2}, {0, 0.3}, {1, 0.4}, {0, 0.5}}));
  const auto evals = drive(e, cfg);
  ASSERT_EQ(evals.size(), 6u);
  EXPECT_DOUBLE_EQ(e.search_cost(), 14.0);
  for (const auto &ev : evals) EXPECT_NE(ev.request.phase, Phase::confirm);
}

TEST(Engine, AskIsIdempotentUntilTell) {
  auto cfg = config(MethodKind::random, {0, 2});
  Engine e(cfg, nullptr);
  const auto a = e.ask(), b = e.ask();
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->x, b->x);
  EXPECT_EQ(a->seed, b->seed);
  const auto evals = drive(e, cfg);
  EXPECT_EQ(evals.size(), 8u);  // 2 design + 6 iterations
  for (const auto &ev : evals)
    for (size_t k = 0; k < 3; ++k) {
      EXPECT_GE(ev.request.x[k], cfg.lower[k]);
      EXPECT_LE(ev.request.x[k], cfg.upper[k]);
    }
}

// A real run on the Forrester plugins with entropy search; `stop_after`
// evaluations are done by one engine, the rest by a fresh one told them.
// model: the campaign's "model" keys besides the type (default refit_every 2).
std::vector<Evaluation> forrester_run(const std::string &method, const std::string &acq, size_t stop_after,
                                      const std::string &model_type = "whole",
                                      const json &model = {{"refit_every", 2}}, int iterations = 4) {
  json doc = json::parse(R"J({"system": {"levels": ["forrester-low", "forrester-high"],
                                        "specification": {"formula": "always (y >= 0)"}},
                             "initial": {"points": [4, 2]}})J");
  doc["budget"] = {{"iterations", iterations}};
  doc["method"] = {{"name", method}, {"acquisition", acq}};
  doc["model"] = model;
  doc["model"]["type"] = model_type;
  const Campaign c = parse_campaign(doc, "forrester.json");
  System system(c, test::registry());
  auto make = [&] {
    return std::make_unique<Engine>(
        engine_config(c, c.methods[0], 5, system.space().lower, system.space().upper, system.costs()),
        method == "random" ? nullptr : make_proposer(c, c.methods[0], system, test::registry(), 5));
  };
  auto engine = make();
  std::vector<Evaluation> done;
  for (auto r = engine->ask(); r && done.size() < stop_after; r = engine->ask()) {
    engine->tell(*r, system.evaluate(r->x, r->level, r->seed));
    done = engine->evaluations();
  }
  auto resumed = make();
  for (const auto &e : done) resumed->tell(e.request, e.result);
  while (auto r = resumed->ask()) resumed->tell(*r, system.evaluate(r->x, r->level, r->seed));
  return resumed->evaluations();
}

void expect_same_decisions(const std::vector<Evaluation> &a, const std::vector<Evaluation> &b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].request.x, b[i].request.x) << "evaluation " << i;
    EXPECT_EQ(a[i].request.level, b[i].request.level) << "evaluation " << i;
    EXPECT_EQ(a[i].request.seed, b[i].request.seed) << "evaluation " << i;
    EXPECT_EQ(a[i].result.robustness, b[i].result.robustness) << "evaluation " << i;
  }
}

TEST(EngineOnForrester, MfboResumedAnywhereDecidesAlike) {
  const auto full = forrester_run("mfbo", "entropy-search", 1000);
  ASSERT_GE(full.size(), 10u);  // 6 design + 4 search (+ confirmations)
  int search = 0;
  for (const auto &e : full) search += e.request.phase == Phase::search;
  EXPECT_EQ(search, 4);
  // Resuming right after a refit iteration and in between (refit_every 2).
  for (size_t cut : {6u, 7u, 8u}) expect_same_decisions(full, forrester_run("mfbo", "entropy-search", cut));
}

TEST(EngineOnForrester, BoSearchesTheTopLevelOnly) {
  const auto full = forrester_run("bo", "ei", 1000);
  ASSERT_EQ(full.size(), 6u);  // 2 design + 4 search
  for (const auto &e : full) EXPECT_EQ(e.request.level, 1u);
  expect_same_decisions(full, forrester_run("bo", "ei", 3));
}

TEST(EngineOnForrester, PerPredicateModelRuns) {
  const auto full = forrester_run("mfbo", "ei", 1000, "per-predicate");
  int search = 0;
  for (const auto &e : full) search += e.request.phase == Phase::search;
  EXPECT_EQ(search, 4);
  expect_same_decisions(full, forrester_run("mfbo", "ei", 7, "per-predicate"));
}

// Refit "when-moved" at its extremes is refit "always": a threshold no gain
// reaches here (the largest allowed) refits only at the scheduled iterations (refit_every's), one every
// gain passes refits at every iteration; in between it is pure (resumed
// anywhere, the same decisions) and differs from both.
TEST(EngineOnForrester, RefitWhenMovedAtItsExtremesIsRefitAlways) {
  const json never = {{"refit", "when-moved"}, {"refit_every", 3}, {"refit_gain", 1e12}};
  expect_same_decisions(forrester_run("mfbo", "ei", 1000, "whole", {{"refit_every", 3}}, 7),
                        forrester_run("mfbo", "ei", 1000, "whole", never, 7));
  const json every = {{"refit", "when-moved"}, {"refit_gain", 1e-300}};
  expect_same_decisions(forrester_run("mfbo", "ei", 1000, "whole", {{"refit", "always"}}, 7),
                        forrester_run("mfbo", "ei", 1000, "whole", every, 7));
}

TEST(EngineOnForrester, RefitWhenMovedResumedAnywhereDecidesAlike) {
  const json moved = {{"refit", "when-moved"}, {"refit_every", 4}, {"refit_gain", 0.5}};
  const auto full = forrester_run("mfbo", "ei", 1000, "whole", moved, 7);
  for (size_t cut : {6u, 8u, 10u}) expect_same_decisions(full, forrester_run("mfbo", "ei", cut, "whole", moved, 7));
  const auto per_predicate = forrester_run("mfbo", "ei", 1000, "per-predicate", moved, 7);
  expect_same_decisions(per_predicate, forrester_run("mfbo", "ei", 9, "per-predicate", moved, 7));
}

// The combined prediction is the prediction of the component the tree
// selects by its mean: compared with each component's own prediction.
TEST(TreeSurrogate, FollowsTheWinningComponentOfTheTree) {
  const size_t n = 6;
  model::RowMatrix x(n, 1);
  std::vector<uint32_t> lv(n, 0);
  Eigen::VectorXd ya(n), yb(n);
  for (size_t i = 0; i < n; ++i) {
    x(i, 0) = i / 5.0;
    ya[i] = std::sin(6 * x(i, 0));
    yb[i] = 0.5 - x(i, 0);
  }
  auto a = std::make_shared<model::MultiFidelityGp>(1, 1), b = std::make_shared<model::MultiFidelityGp>(1, 1);
  a->set_data(x, lv, ya);
  b->set_data(x, lv, yb);
  // min(pa, -max(pb, pa)) = min(pa, -pb, -pa) in tree form.
  std::vector<sdk::SpecNode> tree(6);
  tree[0] = {MFAL_SPEC_MIN, -1, {1, 2}};
  tree[1] = {MFAL_SPEC_LEAF, 0, {}};
  tree[2] = {MFAL_SPEC_NEG, -1, {3}};
  tree[3] = {MFAL_SPEC_MAX, -1, {4, 5}};
  tree[4] = {MFAL_SPEC_LEAF, 1, {}};
  tree[5] = {MFAL_SPEC_LEAF, 0, {}};
  std::vector<double> whole(n);
  TreeSurrogate t({a, b}, tree, x, lv, whole);
  std::vector<double> pts;
  for (int k = 0; k <= 40; ++k) {
    const double p = k / 40.0 - 0.1 + 0.013;
    double ma, va, mb, vb, m, v, gm, gv;
    a->predict(&p, 0, ma, va, nullptr, nullptr);
    b->predict(&p, 0, mb, vb, nullptr, nullptr);
    t.predict(&p, 0, m, v, &gm, &gv);
    const double expected = std::min(ma, -std::max(mb, ma));
    EXPECT_DOUBLE_EQ(m, expected);
    EXPECT_DOUBLE_EQ(v, ma == -expected || ma == expected ? va : vb);
    pts.push_back(p);
  }
  // Joint covariance: the winner's block, zero across components.
  std::vector<uint32_t> levels(pts.size(), 0);
  std::vector<double> mean(pts.size()), cov(pts.size() * pts.size());
  t.joint(pts.data(), levels.data(), pts.size(), mean.data(), cov.data());
  for (size_t i = 0; i < pts.size(); ++i) {
    double m, v;
    t.predict(&pts[i], 0, m, v, nullptr, nullptr);
    EXPECT_NEAR(mean[i], m, 1e-9);
    EXPECT_NEAR(cov[i * pts.size() + i], v, 1e-9);
    for (size_t j = 0; j < pts.size(); ++j)
      if (t.winner(&pts[i], 0).component != t.winner(&pts[j], 0).component) EXPECT_EQ(cov[i * pts.size() + j], 0.0);
  }
}

}  // namespace
}  // namespace mfal::campaign
