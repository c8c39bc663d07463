// The progress line's remaining-time estimate: how much of a run's budget is
// spent (total cost, confirmations included, against budget.total_cost; the
// design and search evaluations against the planned ones otherwise), and
// the estimate from the rate this process spends budget at, on a test clock.
#include "campaign/progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace mfal::campaign {
namespace {

EvalResult result(double robustness, double cost) {
  EvalResult r;
  r.robustness = robustness;
  r.cost = cost;
  return r;
}

// Every search step asks for level 0 in the middle of the box.
class LowLevel final : public Proposer {
 public:
  Proposal propose(const Observations &, int, uint64_t) override { return {{0.5}, 0, 0.0, 0.0}; }
};

EngineConfig two_levels() {
  EngineConfig c;
  c.method = MethodKind::mfbo;
  c.lower = {0.0};
  c.upper = {1.0};
  c.costs = {1.0, 4.0};
  c.initial.points = {2, 1};
  c.confirm = ConfirmWhen::immediately;
  return c;
}

// Runs the engine for `n` evaluations: level 0 always fails (so each is
// confirmed on level 1 right away), level 1 never does.
void tell(Engine &engine, int n) {
  for (int i = 0; i < n; ++i) {
    const auto req = engine.ask();
    ASSERT_TRUE(req) << "the engine stopped after " << i << " evaluations";
    engine.tell(*req, result(req->level == 0 ? -1.0 : 1.0, engine.config().costs[req->level]));
  }
}

TEST(BudgetSpent, TotalCostBudgetCountsConfirmations) {
  EngineConfig c = two_levels();
  c.budget.iterations = 1000;  // never the limit: the cost is
  c.budget.total_cost = 40.0;
  Engine engine(c, std::make_unique<LowLevel>());
  EXPECT_EQ(budget_spent(engine), 0.0);
  // Design 1 + 1 + 4, the confirmation of the second low design point (the
  // first is the top design point) 4, search 1 and its confirmation 4, search
  // 1 (the same point: confirmed already).
  tell(engine, 7);
  ASSERT_EQ(engine.total_cost(), 16.0);
  ASSERT_EQ(engine.search_cost(), 8.0);  // what a search-cost estimate would use
  EXPECT_DOUBLE_EQ(budget_spent(engine), 16.0 / 40.0);
  // Spent to the last unit the budget affords.
  while (const auto req = engine.ask()) engine.tell(*req, result(req->level == 0 ? -1.0 : 1.0, c.costs[req->level]));
  EXPECT_DOUBLE_EQ(budget_spent(engine), engine.total_cost() / 40.0);
  EXPECT_GT(budget_spent(engine), 0.9);
}

TEST(BudgetSpent, IterationBudgetCountsDesignAndSearch) {
  EngineConfig c = two_levels();
  c.budget.iterations = 6;  // planned: 2 + 1 design + 6 search = 9
  Engine engine(c, std::make_unique<LowLevel>());
  tell(engine, 5);  // 3 design, a confirmation, 1 search
  ASSERT_EQ(engine.evaluations()[3].request.phase, Phase::confirm);
  ASSERT_EQ(engine.evaluations()[4].request.phase, Phase::search);
  EXPECT_DOUBLE_EQ(budget_spent(engine), 4.0 / 9.0);
  // The BO baseline's design is its top-level points only.
  c.method = MethodKind::bo;
  c.budget.iterations = 3;  // planned: 1 + 3
  Engine bo(c, std::make_unique<LowLevel>());
  const auto req = bo.ask();
  bo.tell(*req, result(1.0, 4.0));
  EXPECT_DOUBLE_EQ(budget_spent(bo), 1.0 / 4.0);
}

TEST(BudgetSpent, SearchCostBudgetWhenItEndsTheRunFirst) {
  EngineConfig c = two_levels();
  c.budget.iterations = 100;
  c.budget.cost = 12.0;
  Engine engine(c, std::make_unique<LowLevel>());
  tell(engine, 5);  // search cost 1 + 1 + 4 + 1 (the confirmation is not search)
  EXPECT_DOUBLE_EQ(budget_spent(engine), 7.0 / 12.0);
}

std::string read_all(std::FILE *f) {
  std::rewind(f);
  std::string text;
  char buf[512];
  while (size_t n = std::fread(buf, 1, sizeof buf, f)) text.append(buf, n);
  return text;
}

ProgressUpdate at(size_t run, double spent) {
  ProgressUpdate u;
  u.run = run;
  u.label = "MF-BO";
  u.phase = Phase::search;
  u.best = 0.5;
  u.spent = spent;
  return u;
}

TEST(Progress, RemainingTimeFollowsTheBudgetSpentHere) {
  std::FILE *out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  double now = 100.0;
  Progress progress(2, false, out, [&] { return now; });
  progress.start(0, 0.0);
  progress.start(1, 0.5);  // resumed half way: its first half took no time here
  now += 10.0;
  progress.update(at(0, 0.25));
  // 0.25 of a run in 10 s; left: 0.75 + 0.5 → 50 s.
  EXPECT_NE(read_all(out).find("25% of its budget | best top rho 0.5 | counterexamples 0 | cost 0.0 | elapsed 10s, "
                               "remaining ~50s"),
            std::string::npos)
      << read_all(out);
  now += 10.0;  // plain output prints at most every 2 s
  progress.update(at(1, 0.75));
  // 0.5 spent here in 20 s; left 0.75 + 0.25 → 40 s.
  EXPECT_NE(read_all(out).find("elapsed 20s, remaining ~40s"), std::string::npos) << read_all(out);
  now += 20.0;
  ProgressUpdate done = at(0, 0.6);
  done.finished = true;  // a run that ends before its budget is spent counts as whole
  progress.update(done);
  // Spent here: 1 + 0.25 in 40 s; left 0.25 → 8 s.
  EXPECT_NE(read_all(out).find("[run 1/2 done] MF-BO seed 0: best top rho 0.5, counterexamples 0, cost 0.0 | "
                               "elapsed 40s, remaining ~8s"),
            std::string::npos)
      << read_all(out);
  std::fclose(out);
}

TEST(Progress, NoEstimateBeforeAnythingIsSpent) {
  std::FILE *out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  double now = 0.0;
  Progress progress(1, false, out, [&] { return now; });
  progress.start(0, 0.3);
  now = 5.0;
  progress.update(at(0, 0.3));
  EXPECT_NE(read_all(out).find("remaining ~?"), std::string::npos) << read_all(out);
  std::fclose(out);
}

}  // namespace
}  // namespace mfal::campaign
