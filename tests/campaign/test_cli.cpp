// The command line end to end on real plugins: `mfal run` in every method is
// reproducible bit for bit; `--resume` after SIGKILL of a real run (and a
// torn last journal line) gives the identical result; evaluate, replay,
// report and the suite table; bad input exits 2 naming the pointer.
#include "config/json_file.hpp"
#include "helpers.hpp"
#include "../foundation/process.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

namespace mfal::campaign {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using test::expect_same_runs;
using test::journals;
using test::run_mfal;

TEST(CampaignCli, EveryMethodRunsAndRepeatsBitForBit) {
  const auto dir = test::scratch_dir("cli-repeat");
  const std::string campaign = test::campaign_file("test/forrester.json").string();
  const auto r1 = run_mfal({"run", campaign, "--out", (dir / "a").string(), "--jobs", "2"});
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const auto r2 = run_mfal({"run", campaign, "--out", (dir / "b").string(), "--quiet"});
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  expect_same_runs(dir / "a", dir / "b");
  for (const char *label : {"MF-BO", "BO", "random"}) EXPECT_NE(r1.out.find(label), std::string::npos) << r1.out;
  EXPECT_NE(r1.out.find("paper count"), std::string::npos);
  EXPECT_NE(r1.out.find("report.html"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "a" / "report.html"));
  EXPECT_EQ(journals(dir / "a").size(), 6u);
  // Progress went to stderr (plain lines: not a terminal).
  EXPECT_NE(r1.err.find("[run "), std::string::npos) << r1.err;
  // A second run into the same folder is refused without --resume ...
  const auto again = run_mfal({"run", campaign, "--out", (dir / "a").string()});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
  // ... and resuming a complete campaign changes nothing.
  const auto resumed = run_mfal({"run", campaign, "--out", (dir / "a").string(), "--resume", "-q"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  expect_same_runs(dir / "a", dir / "b");
}

size_t count_lines(const fs::path &file) {
  const std::string t = test::read_text(file);
  return static_cast<size_t>(std::count(t.begin(), t.end(), '\n'));
}

TEST(CampaignCli, ResumeAfterSigkillGivesTheIdenticalResult) {
  const auto dir = test::scratch_dir("cli-resume");
  // One MF-BO run with enough iterations to be killed in the middle.
  json doc = config::load_json_file(test::campaign_file("test/forrester.json"));
  doc.erase("methods");
  doc["method"] = {{"name", "mfbo"}, {"acquisition", "entropy-search"}};
  doc["budget"]["iterations"] = 14;
  doc["seeds"] = json::array({3});
  doc["confirm"] = "immediately";
  const auto campaign = dir / "long.json";
  test::write_text(campaign, doc.dump(2));

  ASSERT_EQ(run_mfal({"run", campaign.string(), "--out", (dir / "whole").string(), "-q"}).exit_code, 0);
  const auto journal = dir / "killed" / "runs" / "mf-bo" / "seed-3" / "journal.jsonl";
  const size_t total = count_lines(dir / "whole" / "runs" / "mf-bo" / "seed-3" / "journal.jsonl");
  ASSERT_GT(total, 16u);

  const pid_t pid = mfal::test::start_process({MFAL_BINARY, "run", campaign.string(), "--out", (dir / "killed").string(), "-q"});
  ASSERT_GT(pid, 0);
  // Kill it once the initial design and a few search iterations are in.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!(fs::exists(journal) && count_lines(journal) >= 10) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  const size_t kept = count_lines(journal);
  EXPECT_LT(kept, total);
  EXPECT_GE(kept, 10u);
  // A write torn by the kill: a last line without its newline.
  {
    std::FILE *f = std::fopen(journal.c_str(), "ab");
    std::fputs(R"({"type":"evaluation","index":)", f);
    std::fclose(f);
  }
  const auto r = run_mfal({"run", campaign.string(), "--out", (dir / "killed").string(), "--resume", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_lines(journal), total);
  expect_same_runs(dir / "whole", dir / "killed");
  EXPECT_EQ(test::read_text(dir / "whole" / "evaluations.csv").size() > 0, true);
}

TEST(CampaignCli, ResumeRefusesAnotherCampaignsJournal) {
  const auto dir = test::scratch_dir("cli-hash");
  json doc = config::load_json_file(test::campaign_file("test/forrester.json"));
  doc["methods"] = json::array({{{"name", "random"}}});
  doc["budget"]["iterations"] = 2;
  test::write_text(dir / "c.json", doc.dump());
  ASSERT_EQ(run_mfal({"run", (dir / "c.json").string(), "--out", (dir / "out").string(), "-q"}).exit_code, 0);
  doc["budget"]["iterations"] = 3;
  doc["initial"]["points"] = {5, 2};
  test::write_text(dir / "c.json", doc.dump());
  const auto r = run_mfal({"run", (dir / "c.json").string(), "--out", (dir / "out").string(), "--resume", "-q"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("belongs to another campaign"), std::string::npos) << r.err;
  // What changed, as pointers into the campaign file.
  const std::string file = (dir / "c.json").string();
  EXPECT_NE(r.err.find(file + ":/initial/points/0: was 4, now 5\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(file + ":/budget/iterations: was 2, now 3 (a larger budget)\n"), std::string::npos) << r.err;
}

TEST(CampaignCli, EvaluatePrintsOneEvaluation) {
  const std::string campaign = test::campaign_file("test/forrester.json").string();
  const auto r = run_mfal({"evaluate", campaign, "--level", "1", "--param", "x=0.1", "--seed", "4"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_DOUBLE_EQ(j.at("robustness").get<double>(), std::pow(6 * 0.1 - 2, 2) * std::sin(12 * 0.1 - 4));
  EXPECT_TRUE(j.at("falsified").get<bool>());
  EXPECT_EQ(j.at("simulator"), "forrester-high");
  EXPECT_EQ(j.at("cost"), 5.0);
  EXPECT_EQ(j.at("predicates").size(), 1u);
  EXPECT_EQ(j.at("steps"), 1);
  const auto low = json::parse(run_mfal({"evaluate", campaign, "--level", "0", "--param", "x=0.1"}).out);
  EXPECT_NE(low.at("robustness"), j.at("robustness"));

  const auto bad = run_mfal({"evaluate", campaign, "--level", "1", "--param", "q=0.1"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("'q' is not a searched parameter"), std::string::npos) << bad.err;
  const auto outside = run_mfal({"evaluate", campaign, "--level", "1", "--param", "x=3"});
  EXPECT_EQ(outside.exit_code, 2);
  EXPECT_NE(outside.err.find("outside"), std::string::npos) << outside.err;
  EXPECT_EQ(run_mfal({"evaluate", campaign, "--level", "2"}).exit_code, 2);
}

TEST(CampaignCli, ReplayAndReport) {
  const auto dir = test::scratch_dir("cli-replay");
  const std::string campaign = test::campaign_file("test/forrester.json").string();
  ASSERT_EQ(run_mfal({"run", campaign, "--out", (dir / "r").string(), "-q"}).exit_code, 0);
  const json cx = config::load_json_file(dir / "r" / "counterexamples.json").at("counterexamples");
  ASSERT_FALSE(cx.empty());
  const size_t k = cx.size() - 1;
  const auto r = run_mfal({"replay", (dir / "r").string(), "--counterexample", std::to_string(k), "--out",
                           (dir / "t.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json t = config::load_json_file(dir / "t.json");
  EXPECT_EQ(t.at("robustness").get<double>(), cx[k].at("robustness").get<double>());
  EXPECT_EQ(t.at("observations").size(), 2u);  // after reset, after the one step
  EXPECT_EQ(t.at("signals").front(), "y");
  EXPECT_EQ(t.at("observations")[0][0].get<double>(), t.at("robustness").get<double>());  // y is the robustness here
  EXPECT_NE(r.err.find("identical to the journal"), std::string::npos) << r.err;
  EXPECT_EQ(run_mfal({"replay", (dir / "r").string(), "--counterexample", "999"}).exit_code, 2);

  const auto rep = run_mfal({"report", (dir / "r").string(), "-o", (dir / "x.html").string()});
  ASSERT_EQ(rep.exit_code, 0) << rep.err;
  EXPECT_NE(test::read_text(dir / "x.html").find("<svg"), std::string::npos);
  // The parent folder is a suite of one; an empty folder is no results folder.
  EXPECT_EQ(run_mfal({"report", dir.string(), "-o", (dir / "suite.html").string()}).exit_code, 0);
  fs::create_directories(dir / "empty");
  const auto empty = run_mfal({"report", (dir / "empty").string()});
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.err.find("not a results folder"), std::string::npos) << empty.err;
}

TEST(CampaignCli, SuiteOfAFolderPrintsTheComparisonTable) {
  const auto dir = test::scratch_dir("cli-suite");
  const auto r = run_mfal({"run", test::campaign_file("test").string(), "--out", (dir / "suite").string(), "-j", "2", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("saved vs BO"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("forrester"), std::string::npos);
  EXPECT_NE(r.out.find("currin-per-predicate"), std::string::npos);
  const json suite = config::load_json_file(dir / "suite" / "suite.json");
  EXPECT_EQ(suite.at("rows").size(), 4u);  // forrester: 3 methods; currin: 1
  for (const auto &row : suite.at("rows"))
    if (row.at("experiment") == "forrester" && row.at("method") == "bo")
      EXPECT_DOUBLE_EQ(row.at("top_level_saved_vs_bo").at("mean").get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(dir / "suite" / "forrester" / "summary.json"));
  EXPECT_TRUE(fs::exists(dir / "suite" / "report.html"));
}

TEST(CampaignCli, BadCampaignExitsTwoNamingThePointer) {
  const auto dir = test::scratch_dir("cli-bad");
  test::write_text(dir / "bad.json", R"J({"system": {"levels": ["forrester-low"], "specification": "stl"},
                                         "budget": {"iterations": 3, "cots": 4}})J");
  const auto r = run_mfal({"run", (dir / "bad.json").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.json: /budget/cots: unknown property"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace mfal::campaign
