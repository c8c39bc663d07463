// `mpirun -n K mfal run CAMPAIGN` (rank 0 drives, K-1 ranks evaluate) gives
// the single-process results for the same campaign and batch: with one and
// with two evaluator ranks, for a campaign of two methods whose runs share
// the ranks; and when an evaluator rank is killed in the middle of the
// campaign (its evaluation runs again on the other rank, the campaign
// completes, every evaluation is recorded once).
#include "config/json_file.hpp"
#include "process.hpp"
#include "../campaign/helpers.hpp"
#include "journal_lines.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <future>
#include <map>
#include <set>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

namespace mfal::campaign {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

using test::evaluations_of;
using test::lines_of;

std::vector<std::string> mpirun(const std::string &ranks) {
  return {MFAL_MPIRUN, "-n", ranks, "--oversubscribe", "--allow-run-as-root"};
}

TEST(Mpi, RanksGiveTheSingleProcessResults) {
  const auto dir = test::scratch_dir("scale-mpi");
  json doc = config::load_json_file(test::campaign_file("test/forrester.json"));
  doc["methods"] = json::array({json{{"name", "mfbo"}, {"acquisition", "entropy-search"}, {"batch", 3}},
                                json{{"name", "bo"}, {"acquisition", "ei"}, {"batch", 2}}});
  doc["seeds"] = json::array({2});
  doc["confirm"] = "immediately";
  const fs::path file = dir / "mpi.json";
  test::write_text(file, doc.dump(2));

  const auto single = test::run_mfal({"run", file.string(), "--out", (dir / "single").string(), "-q"});
  ASSERT_EQ(single.exit_code, 0) << single.err;
  for (const char *ranks : {"2", "3"}) {
    const fs::path out = dir / (std::string("ranks-") + ranks);
    auto argv = mpirun(ranks);
    argv.insert(argv.end(), {MFAL_BINARY, "run", file.string(), "--out", out.string(), "-q"});
    const auto r = mfal::test::run_process(argv);
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    for (const char *label : {"mf-bo", "bo"}) {
      const fs::path journal = fs::path("runs") / label / "seed-2" / "journal.jsonl";
      const auto expected = evaluations_of(dir / "single" / journal);
      ASSERT_GE(expected.size(), 7u);  // the design and 5 iterations at least
      EXPECT_EQ(evaluations_of(out / journal), expected) << ranks << " ranks, " << label;
    }
    auto counterexamples = [](const fs::path &d) {
      json list = config::load_json_file(d / "counterexamples.json").at("counterexamples");
      for (auto &c : list) c.erase("replay");  // names the results folder
      return list;
    };
    EXPECT_EQ(counterexamples(out), counterexamples(dir / "single"));
  }
}

// The pid of the process mpirun (pid `launcher`) started as MPI rank `rank`
// (its direct child with OMPI_COMM_WORLD_RANK=rank; a rank's own worker
// processes are its children, not mpirun's), or -1.
pid_t rank_pid(pid_t launcher, int rank) {
  for (const auto &entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    std::getline(stat, line);
    const size_t close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state;
    pid_t parent = 0;
    rest >> state >> parent;
    if (parent != launcher) continue;
    std::ifstream env(entry.path() / "environ", std::ios::binary);
    const std::string want = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
    for (std::string var; std::getline(env, var, '\0');)
      if (var == want) return static_cast<pid_t>(std::stol(name));
  }
  return -1;
}

TEST(Mpi, ADeadRankCostsItsEvaluationsInFlightNotTheCampaign) {
  const auto dir = test::scratch_dir("scale-mpi-dead");
  json doc = config::load_json_file(test::campaign_file("test/forrester.json"));
  doc.erase("methods");
  doc["method"] = {{"name", "bo"}, {"acquisition", "ei"}, {"batch", 2}};
  doc["budget"]["iterations"] = 6;
  doc["seeds"] = json::array({4});
  // 300 ms per evaluation: the kill lands while both ranks are busy.
  doc["system"]["levels"] = json::array({json{{"simulator", "forrester-low"}, {"config", {{"delay_ms", 300.0}}}},
                                         json{{"simulator", "forrester-high"}, {"config", {{"delay_ms", 300.0}}}}});
  const fs::path file = dir / "dead.json";
  test::write_text(file, doc.dump(2));
  // The single-process reference runs beside the MPI job (both mostly sleep).
  auto single = std::async(std::launch::async,
                           [&] { return test::run_mfal({"run", file.string(), "--out", (dir / "single").string(), "-q"}); });
  const fs::path journal = fs::path("runs") / "bo" / "seed-4" / "journal.jsonl";
  const size_t evaluations_in_all = 8;  // the design of 2 and 6 iterations

  // mpirun in the background (--enable-recovery: the job outlives a rank).
  const fs::path out = dir / "ranks", err = dir / "mpirun.err";
  auto argv = mpirun("3");
  argv.insert(argv.end(), {"--enable-recovery", MFAL_BINARY, "run", file.string(), "--out", out.string(),
                           "--rank-timeout", "2", "-q"});
  const pid_t launcher = mfal::test::start_process(argv, "/dev/null", err.string());
  ASSERT_GT(launcher, 0);
  // Kill rank 1 once the search is under way with evaluations in flight.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  size_t results = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    size_t requests = 0;
    results = 0;
    if (fs::exists(out / journal))
      for (const auto &j : lines_of(out / journal)) {
        requests += j.at("type") == "request";
        results += j.at("type") == "evaluation";
      }
    if (results >= 4 && requests >= results + 2) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const pid_t victim = rank_pid(launcher, 1);
  ASSERT_GT(victim, 0) << "no rank 1 among mpirun's children";
  ASSERT_LT(results, evaluations_in_all) << "the campaign ended before the kill";
  ::kill(victim, SIGKILL);
  int status = 0;
  ::waitpid(launcher, &status, 0);
  std::ifstream in(err);
  const std::string messages((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "mpirun: wait status " << status << "\n" << messages;
  EXPECT_NE(messages.find("rank 1 has been silent for 2 s: taken for dead; its evaluation"), std::string::npos)
      << messages;
  const auto reference = single.get();
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  const auto expected = evaluations_of(dir / "single" / journal);
  ASSERT_EQ(expected.size(), evaluations_in_all);
  EXPECT_EQ(evaluations_of(out / journal), expected);  // complete, each evaluation once
  std::set<size_t> asked;
  for (const auto &j : lines_of(out / journal))
    if (j.at("type") == "request") EXPECT_TRUE(asked.insert(j.at("index").get<size_t>()).second);
  EXPECT_EQ(asked.size(), expected.size());
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

}  // namespace
}  // namespace mfal::campaign
