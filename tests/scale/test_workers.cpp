// Evaluation workers end to end (`mfal run --workers W`): q = 1 gives the
// evaluations the sequential engine gave before batches existed (a journal
// recorded then); the results depend on q, not on W; a slow simulator keeps
// every worker busy; SIGKILL with evaluations in flight, then --resume:
// nothing lost, nothing run or counted twice.
#include "config/json_file.hpp"
#include "../campaign/helpers.hpp"
#include "journal_lines.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace mfal::campaign {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using test::run_mfal;

using test::evaluations_of;
using test::lines_of;

fs::path journal_of(const fs::path &out, const std::string &label, int seed) {
  return out / "runs" / label / ("seed-" + std::to_string(seed)) / "journal.jsonl";
}

// The Forrester test campaign, one method, with batch q and a simulator that
// sleeps delay_ms per evaluation.
fs::path campaign(const fs::path &dir, const std::string &name, int q, double delay_ms, int iterations = 8) {
  json doc = config::load_json_file(test::campaign_file("test/forrester.json"));
  doc["name"] = name;
  doc.erase("methods");
  doc["method"] = {{"name", "bo"}, {"acquisition", "ei"}, {"batch", q}};
  doc["budget"]["iterations"] = iterations;
  doc["seeds"] = json::array({4});
  doc["system"]["levels"] = json::array({json{{"simulator", "forrester-low"}, {"config", {{"delay_ms", delay_ms}}}},
                                         json{{"simulator", "forrester-high"}, {"config", {{"delay_ms", delay_ms}}}}});
  const fs::path file = dir / (name + ".json");
  test::write_text(file, doc.dump(2));
  return file;
}

// Recorded with the engine before batches (commit 615b94e, `mfal run
// campaigns/test/forrester.json --out DIR`): BO with EI and random search.
// (Its MF-BO runs used entropy search, whose values main has changed since,
// so they are no reference any more.)
TEST(Workers, QOneGivesTheSequentialEnginesEvaluations) {
  const auto dir = test::scratch_dir("scale-q1");
  for (const char *workers : {"1", "3"}) {
    const fs::path out = dir / (std::string("w") + workers);
    const auto r = run_mfal({"run", test::campaign_file("test/forrester.json").string(), "--out", out.string(),
                             "--workers", workers, "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const std::string label : {"bo", "random"})
      for (int seed : {0, 1}) {
        const fs::path reference =
            fs::path(MFAL_TESTDATA_DIR) / "scale" / "forrester-before-batches" / label / ("seed-" + std::to_string(seed) + ".jsonl");
        const auto expected = evaluations_of(reference);
        ASSERT_FALSE(expected.empty()) << reference;
        EXPECT_EQ(evaluations_of(journal_of(out, label, seed)), expected) << label << " seed " << seed;
      }
  }
}

TEST(Workers, ResultsDependOnTheBatchNotOnTheWorkers) {
  const auto dir = test::scratch_dir("scale-workers");
  const auto file = campaign(dir, "q3", 3, 0.0);
  std::map<size_t, json> first;
  for (const char *workers : {"1", "2", "3"}) {
    const fs::path out = dir / (std::string("w") + workers);
    const auto r = run_mfal({"run", file.string(), "--out", out.string(), "--workers", workers, "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto evals = evaluations_of(journal_of(out, "bo", 4));
    ASSERT_EQ(evals.size(), 10u);  // 2 design + 8 iterations
    if (first.empty()) first = evals;
    EXPECT_EQ(evals, first) << workers << " workers";
  }
}

// In journal order: when a result comes back, every worker was busy, unless
// the window made the engine wait for an older result (the previous result
// was a newer request's). A synchronous batch (ask q, wait for all q) fails.
TEST(Workers, ASlowSimulatorKeepsEveryWorkerBusy) {
  const auto dir = test::scratch_dir("scale-busy");
  const auto file = campaign(dir, "busy", 2, 150.0);
  const auto r = run_mfal({"run", file.string(), "--out", (dir / "out").string(), "--workers", "2", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::set<size_t> in_flight;
  size_t results = 0, idle = 0, explained = 0;
  long previous = -1;
  const auto lines = lines_of(journal_of(dir / "out", "bo", 4));
  size_t total = 0;
  for (const auto &j : lines) total += j.at("type") == "evaluation";
  for (const auto &j : lines) {
    if (j.at("type") == "request") in_flight.insert(j.at("index").get<size_t>());
    if (j.at("type") != "evaluation") continue;
    const size_t index = j.at("index").get<size_t>();
    ++results;
    if (results < total && in_flight.size() < 2) {
      if (previous > static_cast<long>(index))
        ++explained;
      else
        ++idle;
    }
    in_flight.erase(index);
    previous = static_cast<long>(index);
  }
  EXPECT_EQ(results, 10u);
  EXPECT_EQ(idle, 0u) << "a worker idled although the engine could have asked (" << explained
                      << " waits for an older result)";
}

TEST(Workers, SigkillWithEvaluationsInFlightThenResume) {
  const auto dir = test::scratch_dir("scale-kill");
  const auto file = campaign(dir, "kill", 3, 120.0, 10);
  ASSERT_EQ(run_mfal({"run", file.string(), "--out", (dir / "whole").string(), "--workers", "3", "-q"}).exit_code, 0);
  const auto whole = evaluations_of(journal_of(dir / "whole", "bo", 4));
  ASSERT_EQ(whole.size(), 12u);

  const fs::path journal = journal_of(dir / "killed", "bo", 4);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(MFAL_BINARY, MFAL_BINARY, "run", file.c_str(), "--out", (dir / "killed").c_str(), "--workers", "3",
            "-q", static_cast<char *>(nullptr));
    ::_exit(127);
  }
  // Kill once some search results are in and evaluations are in flight.
  auto state = [&] {
    size_t requests = 0, results = 0;
    if (fs::exists(journal))
      for (const auto &j : lines_of(journal)) {
        requests += j.at("type") == "request";
        results += j.at("type") == "evaluation";
      }
    return std::make_pair(requests, results);
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    const auto [requests, results] = state();
    if (results >= 5 && requests > results) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  const auto [requests, results] = state();
  ASSERT_GT(requests, results) << "no evaluation was in flight";
  ASSERT_LT(results, whole.size());

  const auto r = run_mfal({"run", file.string(), "--out", (dir / "killed").string(), "--resume", "--workers", "3", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(evaluations_of(journal), whole);  // nothing lost, nothing twice (evaluations_of checks)
  // Every request line once: the in-flight ones were run again, not re-asked.
  std::set<size_t> asked;
  for (const auto &j : lines_of(journal))
    if (j.at("type") == "request") EXPECT_TRUE(asked.insert(j.at("index").get<size_t>()).second);
  EXPECT_EQ(asked.size(), whole.size());
}

}  // namespace
}  // namespace mfal::campaign
