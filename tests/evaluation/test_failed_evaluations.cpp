// A failed evaluation through the campaign: the journal keeps its reason and
// message, the model never sees it, on_failure "counterexample" makes a
// lower-level failure a counterexample the top level confirms, and the
// results count it as the rule says.
#include "campaign/engine.hpp"
#include "campaign/journal.hpp"
#include "campaign/results.hpp"
#include "common/errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include <unistd.h>

namespace mfal::campaign {
namespace {

using evaluation::FailureReason;
using evaluation::OnFailure;

EvalResult ok(double rho) {
  EvalResult r;
  r.robustness = rho;
  r.predicates = {rho};
  r.cost = 1.0;
  return r;
}

EvalResult failed(FailureReason reason, const std::string &message) {
  EvalResult r;
  r.robustness = std::numeric_limits<double>::quiet_NaN();
  r.cost = 1.0;
  r.failure = evaluation::Failure{reason, message};
  return r;
}

// Records what the model would be fitted to.
struct RecordingProposer : Proposer {
  std::vector<Observations> *seen;
  explicit RecordingProposer(std::vector<Observations> *s) : seen(s) {}
  Proposal propose(const Observations &data, int, uint64_t) override {
    seen->push_back(data);
    return {{0.5}, 0};
  }
};

EngineConfig two_levels(OnFailure rule) {
  EngineConfig c;
  c.method = MethodKind::mfbo;
  c.lower = {0.0};
  c.upper = {1.0};
  c.costs = {1.0, 5.0};
  c.initial.points = {2, 1};
  c.initial.nested = false;  // else the top level has run the failed point already
  c.budget.iterations = 1;
  c.confirm = ConfirmWhen::end;
  c.on_failure = rule;
  return c;
}

// Runs the engine with the first evaluation failing and every other one
// giving robustness 1; returns the requests it asked for.
std::vector<Request> run(OnFailure rule, std::vector<Observations> &seen) {
  Engine engine(two_levels(rule), std::make_unique<RecordingProposer>(&seen));
  std::vector<Request> asked;
  while (auto req = engine.ask()) {
    asked.push_back(*req);
    engine.tell(*req, asked.size() == 1 ? failed(FailureReason::crash, "boom") : ok(1.0));
  }
  return asked;
}

TEST(FailedEvaluation, NeverReachesTheModel) {
  std::vector<Observations> seen;
  run(OnFailure::skip, seen);
  ASSERT_EQ(seen.size(), 1u);   // one search iteration
  EXPECT_EQ(seen[0].size(), 2u);  // three evaluations told, the failed one left out
  for (double y : seen[0].y) EXPECT_EQ(y, 1.0);
}

TEST(FailedEvaluation, SkipMeansNoConfirmation) {
  std::vector<Observations> seen;
  const auto asked = run(OnFailure::skip, seen);
  ASSERT_EQ(asked.size(), 4u);  // 3 initial + 1 search
  for (const auto &r : asked) EXPECT_NE(r.phase, Phase::confirm);
}

TEST(FailedEvaluation, CounterexampleRuleConfirmsALowerLevelFailureOnTheTopLevel) {
  std::vector<Observations> seen;
  const auto asked = run(OnFailure::counterexample, seen);
  ASSERT_EQ(asked.size(), 5u);
  EXPECT_EQ(asked.back().phase, Phase::confirm);
  EXPECT_EQ(asked.back().level, 1u);
  ASSERT_TRUE(asked.back().confirms);
  EXPECT_EQ(*asked.back().confirms, 0u);
  EXPECT_EQ(asked.back().x, asked.front().x);
  EXPECT_EQ(seen[0].size(), 2u);  // still not a number for the model
}

TEST(FailedEvaluation, CountsAsTheRuleSays) {
  EXPECT_FALSE(is_counterexample(failed(FailureReason::timeout, ""), OnFailure::skip));
  EXPECT_TRUE(is_counterexample(failed(FailureReason::timeout, ""), OnFailure::counterexample));
  EXPECT_TRUE(is_counterexample(ok(-0.1), OnFailure::skip));
  EXPECT_FALSE(is_counterexample(ok(0.0), OnFailure::counterexample));
}

TEST(FailedEvaluation, JournalKeepsReasonAndMessage) {
  const auto dir = std::filesystem::temp_directory_path() / ("mfal-failed-journal-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto file = dir / "journal.jsonl";
  Evaluation a, b;
  a.index = 0;
  a.request = {Phase::initial, 0, 0, {0.25}, 9};
  a.result = failed(FailureReason::non_finite, "plugin 'x': step: observation 0 is NaN\nsecond line");
  b.index = 1;
  b.request = {Phase::initial, 0, 1, {0.75}, 10};
  b.result = ok(-2.5);
  {
    JournalWriter w(file, nlohmann::json{{"hash", "h"}});
    w.append(a);
    w.append(b);
  }
  const JournalContents j = read_journal(file);
  ASSERT_EQ(j.evaluations.size(), 2u);
  const EvalResult &r = j.evaluations[0].result;
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.failure->reason, FailureReason::non_finite);
  EXPECT_EQ(r.failure->message, a.result.failure->message);
  EXPECT_TRUE(std::isnan(r.robustness));
  EXPECT_EQ(j.evaluations[0].request.x, a.request.x);
  EXPECT_EQ(j.evaluations[0].request.seed, 9u);
  EXPECT_DOUBLE_EQ(r.cost, 1.0);
  ASSERT_TRUE(j.evaluations[1].result.ok());
  EXPECT_EQ(j.evaluations[1].result.robustness, -2.5);
  std::filesystem::remove_all(dir);
}

TEST(FailedEvaluation, UnknownReasonInAJournalIsCorrupt) {
  const auto dir = std::filesystem::temp_directory_path() / ("mfal-failed-journal-bad-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "journal.jsonl";
  {
    std::FILE *f = std::fopen(file.c_str(), "w");
    std::fputs("{\"type\":\"header\"}\n{\"type\":\"evaluation\",\"index\":0,\"phase\":\"initial\",\"iteration\":0,"
               "\"level\":0,\"x\":[0.5],\"seed\":1,\"robustness\":null,\"predicates\":[],\"steps\":0,\"cost\":1,"
               "\"status\":\"failed\",\"failure\":{\"reason\":\"gremlins\",\"message\":\"\"}}\n{}\n",
               f);
    std::fclose(f);
  }
  try {
    read_journal(file);
    FAIL() << "accepted an unknown failure reason";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find(":2: corrupt journal line: unknown failure reason 'gremlins'"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mfal::campaign
