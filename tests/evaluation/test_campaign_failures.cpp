// `mfal run` on a campaign whose simulator crashes, aborts, exits, throws
// and returns NaN at some points: every seed runs to the end (exit 0), each
// failure is in the journal with its reason and in the results, the message
// names x, level and seed; on_failure "counterexample" counts them. The
// same for a simulator whose manifest says it is not fork-safe (no worker
// is forked anyway), whose healthy runs give the in-process journal and
// resume like any. And the
// results folder's lock: a second run on a folder in use is refused (exit 2)
// naming the holder.
#include "faulty_system.hpp"
#include "process.hpp"
#include "scratch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <future>
#include <iostream>
#include <sstream>
#include <thread>

#include <signal.h>
#include <sys/wait.h>

namespace mfal::evaluation::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

mfal::test::ProcessResult mfal_cli(const std::vector<std::string> &args) {
  std::vector<std::string> argv{MFAL_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  return mfal::test::run_process(argv, {{"MFAL_PLUGIN_PATH", std::string(MFAL_EVALUATION_FIXTURE_DIR)}});
}

// A random search over `level` (fx-faulty or its unforkable twin) with
// modes in [min_mode, max_mode).
std::string campaign_file(const fs::path &dir, double max_mode, const json &evaluation,
                          const std::string &level = "fx-faulty", double min_mode = 0.0, int seeds = 3) {
  json doc{{"name", "faulty"},
           {"system", {{"levels", {level}}, {"specification", {{"formula", "always (y > 0)"}}}}},
           {"space", {{"params", {{"mode", {{"lower", min_mode}, {"upper", max_mode}}}, {"y", json::object()}}}}},
           {"method", {{"name", "random"}}},
           {"initial", {{"points", {4}}}},
           {"budget", {{"iterations", 12}}},
           {"seeds", seeds},
           {"evaluation", evaluation}};
  return mfal::test::write_file(dir, "faulty.json", doc.dump());
}

std::vector<json> journal(const fs::path &file) {
  std::ifstream in(file);
  std::vector<json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(json::parse(line));
  return lines;
}

struct Counts {
  int failed = 0, negative = 0;
  std::map<std::string, int> reasons;
};

Counts count(const fs::path &out, uint64_t seed) {
  Counts c;
  for (const auto &j : journal(out / "runs" / "random" / ("seed-" + std::to_string(seed)) / "journal.jsonl")) {
    if (j.at("type") != "evaluation") continue;
    if (j.at("status") == "failed") {
      ++c.failed;
      ++c.reasons[j.at("failure").at("reason").get<std::string>()];
      EXPECT_TRUE(j.at("robustness").is_null());
      EXPECT_FALSE(j.at("failure").at("message").get<std::string>().empty());
    } else {
      c.negative += j.at("robustness").get<double>() < 0;
    }
  }
  return c;
}

TEST(CampaignWithFaults, WorkerProcessesTurnCrashesIntoFailedEvaluations) {
  const auto dir = mfal::test::scratch_dir("faulty-workers");
  const auto out = dir / "out";
  const auto r = mfal_cli({"run", campaign_file(dir, 6.0, {{"timeout", 5}}), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json summary = json::parse(std::ifstream(out / "summary.json"));
  std::map<std::string, int> reasons;
  int failed = 0;
  for (uint64_t seed = 0; seed < 3; ++seed) {
    const Counts c = count(out, seed);
    failed += c.failed;
    for (const auto &[k, v] : c.reasons) reasons[k] += v;
    const json &run = summary.at("runs").at(seed);
    EXPECT_EQ(run.at("evaluations").get<int>(), 16);  // every seed ran to the end
    EXPECT_EQ(run.at("failed_evaluations").get<int>(), c.failed);
    EXPECT_EQ(run.at("paper_count").get<int>(), c.negative);  // skip: failures are not counterexamples
  }
  // 48 evaluations over six modes: crash (segfault, abort, exit), non-finite and plugin-error all occur.
  EXPECT_GT(reasons["crash"], 0);
  EXPECT_GT(reasons["non-finite"], 0);
  EXPECT_GT(reasons["plugin-error"], 0);
  EXPECT_EQ(reasons["timeout"], 0);
  EXPECT_NE(r.err.find("failed (level 0, x = {mode: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the run goes on"), std::string::npos);
  // The summary says how many failed on the level and why; some succeeded,
  // so the run is a success (exit 0 above).
  EXPECT_NE(r.out.find("  failed evaluations:\n    level 0 (fx-faulty): " + std::to_string(failed) + " of 48 (crash " +
                       std::to_string(reasons["crash"]) + ", non-finite " + std::to_string(reasons["non-finite"]) +
                       ", plugin-error " + std::to_string(reasons["plugin-error"]) + "); first: "),
            std::string::npos)
      << r.out;
  // A crash names the plugin and the call it happened in, not only the signal.
  bool named = false;
  for (const auto &j : journal(out / "runs" / "random" / "seed-0" / "journal.jsonl"))
    if (j.value("status", "") == "failed" && j.at("failure").at("reason") == "crash")
      named = named || j.at("failure").at("message").get<std::string>().find(" in step of plugin 'fx-faulty'") !=
                           std::string::npos;
  EXPECT_TRUE(named);
  // evaluations.csv has the status and the reason.
  std::ifstream csv(out / "evaluations.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find(",status,failure"), std::string::npos) << header;
  // The report shows them too: a row per failure (up to 40), the totals.
  std::stringstream report;
  report << std::ifstream(out / "report.html").rdbuf();
  const std::string html = report.str();
  EXPECT_NE(html.find("<h3>Failures</h3>"), std::string::npos);
  for (const char *reason : {"evaluation: crash", "evaluation: non-finite", "evaluation: plugin-error"})
    EXPECT_NE(html.find(reason), std::string::npos) << reason;
  EXPECT_NE(html.find(std::to_string(failed) + " failed evaluation(s) and 0 failed proposal(s) in all (" +
                      std::to_string(std::min(failed, 40)) + " shown)"),
            std::string::npos)
      << failed;
}

// The counterexamples' traces are replayed after the runs in worker
// processes, with the campaign's timeout: a simulator that crashes (y <
// -0.5) or hangs (y < -0.25) when an episode runs a second time costs those
// traces alone; the others are replayed exactly, and each failed replay is
// in counterexample_traces.json (or worst_trace.json), on stderr and in the
// report, with why.
TEST(CampaignWithFaults, ReplaysThatCrashOrHangCostTheirTraceAndSayWhy) {
  const auto dir = mfal::test::scratch_dir("faulty-replays");
  const auto out = dir / "out", marks = dir / "marks";
  fs::create_directories(marks);
  json doc = json::parse(std::ifstream(campaign_file(dir, 1.0, {{"timeout", 1}}, "fx-faulty", 0.0, 1)));
  doc["system"]["levels"] = {{{"simulator", "fx-faulty"},
                              {"config",
                               {{"rerun_dir", marks.string()}, {"rerun_crash_below", -0.5}, {"rerun_hang_below", -0.25}}}}};
  const auto file = mfal::test::write_file(dir, "replays.json", doc.dump());
  const auto r = mfal_cli({"run", file, "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count(out, 0).failed, 0);  // the run itself met every episode once
  const json listed = json::parse(std::ifstream(out / "counterexamples.json")).at("counterexamples");
  const json traces = json::parse(std::ifstream(out / "counterexample_traces.json"));
  std::stringstream report;
  report << std::ifstream(out / "report.html").rdbuf();
  std::map<std::string, int> kinds;
  for (const auto &t : traces) {
    const json &c = listed.at(t.at("counterexample").get<size_t>());
    const double y = c.at("params").at("y").get<double>();
    ASSERT_LT(y, 0.0);
    EXPECT_EQ(t.at("robustness"), c.at("robustness"));
    const std::string line = "counterexample " + std::to_string(t.at("counterexample").get<size_t>()) +
                             " (random seed 0, evaluation " + std::to_string(t.at("evaluation").get<size_t>()) +
                             "): its replay failed: ";
    if (y < -0.5) {
      ++kinds["crash"];
      EXPECT_FALSE(t.contains("trace"));
      EXPECT_EQ(t.at("replay_failure").at("reason"), "crash");
      EXPECT_NE(t.at("replay_failure").at("message").get<std::string>().find(
                    "killed by signal 11 (Segmentation fault) in reset of plugin 'fx-faulty'"),
                std::string::npos)
          << t.dump();
      EXPECT_NE(r.err.find(line + "crash: "), std::string::npos) << r.err;
    } else if (y < -0.25) {
      ++kinds["timeout"];
      EXPECT_FALSE(t.contains("trace"));
      EXPECT_EQ(t.at("replay_failure").at("reason"), "timeout");
      EXPECT_NE(r.err.find(line + "timeout: no result within the evaluation timeout of 1 s"), std::string::npos)
          << r.err;
    } else {
      ++kinds["ok"];
      EXPECT_FALSE(t.contains("replay_failure"));
      EXPECT_EQ(t.at("replayed_robustness"), t.at("robustness"));
      // The initial row and 3 steps, each the searched y.
      EXPECT_EQ(t.at("trace").at("signal_values"), json::array({{y}, {y}, {y}, {y}}));
    }
  }
  // Seed 0 meets all three, and every distinct counterexample has an entry.
  EXPECT_GT(kinds["crash"] * kinds["timeout"] * kinds["ok"], 0) << traces.dump();
  EXPECT_EQ(traces.size(), listed.size());
  EXPECT_NE(report.str().find("replay failed: crash: the worker process was killed by signal 11"), std::string::npos);
  EXPECT_NE(report.str().find("replay failed: timeout: "), std::string::npos);
  // The worst evaluation (y < -0.5) crashed on its replay too.
  const json worst = json::parse(std::ifstream(out / "worst_trace.json"));
  EXPECT_LT(worst.at("robustness").get<double>(), -0.5);
  EXPECT_EQ(worst.at("replay_failure").at("reason"), "crash");
  EXPECT_NE(r.err.find("the worst top-level evaluation (random seed 0, evaluation "), std::string::npos) << r.err;
  EXPECT_NE(report.str().find("faulty: the worst top-level evaluation (random seed 0"), std::string::npos);
}

// A run in which no evaluation of a level succeeded found nothing: exit 3
// (not 0 with "0 confirmed"), the summary and stderr say why, and the crash
// and the hang each name the plugin and the call.
TEST(CampaignWithFaults, RunWhereNoEvaluationSucceededExits3) {
  const auto dir = mfal::test::scratch_dir("faulty-nothing-worked");
  struct Case {
    double min_mode;
    std::string reason, message;
  };
  for (const Case &c : {Case{3.0, "crash", "the worker process was killed by signal 11 (Segmentation fault) in step of "
                                            "plugin 'fx-faulty'"},
                        Case{6.0, "timeout", "the worker process was killed (a new one takes the next evaluation) in "
                                             "step of plugin 'fx-faulty'"}}) {
    const auto out = dir / c.reason;
    json doc = json::parse(std::ifstream(campaign_file(dir, c.min_mode + 0.5, {{"timeout", 0.3}}, "fx-faulty", c.min_mode, 1)));
    doc["initial"]["points"] = {2};
    doc["budget"]["iterations"] = 1;
    const auto file = mfal::test::write_file(dir, c.reason + ".json", doc.dump());
    const auto r = mfal_cli({"run", file, "--out", out.string(), "--quiet"});
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_NE(r.out.find("  failed evaluations:\n    level 0 (fx-faulty): 3 of 3 (" + c.reason + " 3); first: "),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find(c.message), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("mfal: every evaluation of level 0 (fx-faulty) failed (3 of 3; first: "), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("the run found nothing about that level"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(out / "summary.json"));  // the results are written all the same
  }
}

// `plugins check` runs the plugin in a process of its own and probes the
// box: a crash (in every reset, or only at the box's centre) or a hang is
// reported with the signal or the time, the call, the plugin and the probe;
// exit 2 with nothing on stdout.
TEST(PluginsCheck, CrashesAndHangsAreReportedWithTheCallThePluginAndTheProbe) {
  const std::string fixtures = MFAL_EVALUATION_FIXTURE_DIR "/fx_faulty/";
  struct Case {
    std::string manifest, expected;
    std::vector<std::string> extra;
  };
  for (const Case &c :
       {Case{"fx-faulty", "fx-faulty.plugin.json: the plugin crashed: the check process was killed by signal 11 "
                          "(Segmentation fault) in step of plugin 'fx-faulty' (probe centre: mode = 3.5, y = 0)\n", {}},
        Case{"fx-faulty-reset-crash", "the plugin crashed: the check process was killed by signal 11 (Segmentation "
                                      "fault) in reset of plugin 'fx-faulty-reset-crash'\n", {}},
        Case{"fx-faulty-reset-hang", "the plugin hung in reset of plugin 'fx-faulty-reset-hang' (probe centre: mode "
                                     "= 3.5, y = 0): no call into a plugin returned for 0.5 s; the check process was "
                                     "killed", {"--timeout", "0.5"}}}) {
    std::vector<std::string> args = {"plugins", "check", fixtures + c.manifest + ".plugin.json"};
    args.insert(args.end(), c.extra.begin(), c.extra.end());
    const auto r = mfal_cli(args);
    EXPECT_EQ(r.exit_code, 2) << c.manifest << ": " << r.err;
    EXPECT_EQ(r.out, "") << "no partial report";
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
  }
}

// `mfal evaluate` evaluates as `mfal run` does, in a worker process: a
// crash is a failed evaluation naming the call and the plugin (exit 1), and
// a healthy point gives its robustness.
TEST(Evaluate, ACrashIsAFailedEvaluationNotTheEndOfMfal) {
  const auto dir = mfal::test::scratch_dir("faulty-evaluate");
  const auto file = campaign_file(dir, 7.0, {{"timeout", 5}});
  auto r = mfal_cli({"evaluate", file, "--level", "0", "--param", "mode=3.2", "--param", "y=0.5"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const json failed = json::parse(r.out);
  EXPECT_EQ(failed.at("status"), "failed");
  EXPECT_EQ(failed.at("failure").at("reason"), "crash");
  EXPECT_NE(failed.at("failure").at("message").get<std::string>().find(
                "killed by signal 11 (Segmentation fault) in step of plugin 'fx-faulty'"),
            std::string::npos)
      << failed.dump();
  r = mfal_cli({"evaluate", file, "--level", "0", "--param", "mode=0.5", "--param", "y=0.5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out).at("status"), "ok");
  EXPECT_EQ(json::parse(r.out).at("robustness"), 0.5);
}

TEST(CampaignWithFaults, InProcessNanAndThrowAreFailedEvaluationsToo) {
  const auto dir = mfal::test::scratch_dir("faulty-in-process");
  const auto out = dir / "out";
  const auto r = mfal_cli({"run", campaign_file(dir, 3.0, {{"isolation", "in-process"}}), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int failed = 0;
  for (uint64_t seed = 0; seed < 3; ++seed) failed += count(out, seed).failed;
  EXPECT_GT(failed, 0);
}

TEST(CampaignWithFaults, CounterexampleRuleCountsFailures) {
  const auto dir = mfal::test::scratch_dir("faulty-counterexample");
  const auto out = dir / "out";
  const auto r = mfal_cli({"run", campaign_file(dir, 3.0, {{"isolation", "in-process"}, {"on_failure", "counterexample"}}),
                           "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json summary = json::parse(std::ifstream(out / "summary.json"));
  for (uint64_t seed = 0; seed < 3; ++seed) {
    const Counts c = count(out, seed);
    EXPECT_EQ(summary.at("runs").at(seed).at("paper_count").get<int>(), c.failed + c.negative);
  }
}

TEST(CampaignWithFaults, TimeoutNeedsWorkerProcesses) {
  const auto dir = mfal::test::scratch_dir("faulty-timeout-in-process");
  const auto r = mfal_cli({"run", campaign_file(dir, 3.0, {{"isolation", "in-process"}, {"timeout", 1}}), "--out",
                           (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "out" / "campaign.json"));  // no partial output
  EXPECT_NE(r.err.find("/evaluation/timeout"), std::string::npos) << r.err;
}

TEST(ExecedWorkers, CrashAbortExitAndHangOfAnUnforkablePluginAreFailedEvaluations) {
  const auto dir = mfal::test::scratch_dir("faulty-exec");
  const auto out = dir / "out";
  // Modes 3-6 only: segfault, abort, exit(7), hang; fx-faulty-unforkable is "fork_safe": false.
  // 4 design points and 4 iterations: each hang waits out the timeout, and
  // seed 0's 8 points meet all four faults.
  json doc = json::parse(std::ifstream(campaign_file(dir, 7.0, {{"timeout", 0.5}}, "fx-faulty-unforkable", 3.0, 1)));
  doc["budget"]["iterations"] = 4;
  const auto r = mfal_cli({"run", mfal::test::write_file(dir, "exec.json", doc.dump()), "--out", out.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 3) << r.err;  // the run went to the end, and not one evaluation succeeded
  const auto lines = journal(out / "runs" / "random" / "seed-0" / "journal.jsonl");
  std::map<int, int> per_mode;
  for (const auto &j : lines) {
    if (j.at("type") != "evaluation") continue;
    ASSERT_EQ(j.at("status"), "failed") << j.dump();
    const int mode = static_cast<int>(j.at("x").at(0).get<double>());
    const std::string reason = j.at("failure").at("reason"), message = j.at("failure").at("message");
    ++per_mode[mode];
    const std::map<int, std::pair<std::string, std::string>> expected{
        {segfault, {"crash", "signal 11"}},
        {aborts, {"crash", "signal 6"}},
        {exits, {"crash", "exited with status 7"}},
        {hangs, {"timeout", "evaluation timeout of 0.5"}}};
    ASSERT_EQ(expected.count(mode), 1u) << mode;
    EXPECT_EQ(reason, expected.at(mode).first) << message;
    EXPECT_NE(message.find(expected.at(mode).second), std::string::npos) << message;
  }
  int evaluations = 0;
  for (const auto &[mode, n] : per_mode) evaluations += n;
  EXPECT_EQ(evaluations, 8);  // the run went on to the end
  EXPECT_GT(per_mode[segfault] * per_mode[exits] * per_mode[hangs], 0);
}

// Evaluation lines without their times (wall, fit, acquisition: the only
// fields that may differ) and so without the checksum.
std::vector<json> evaluations(const fs::path &journal_file) {
  std::vector<json> out;
  for (auto j : journal(journal_file))
    if (j.at("type") == "evaluation") {
      for (const char *k : {"wall_time", "fit_time", "acq_time", "crc"}) j.erase(k);
      out.push_back(j);
    }
  return out;
}

TEST(ExecedWorkers, HealthyRunGivesTheInProcessJournalAndResumes) {
  const auto dir = mfal::test::scratch_dir("faulty-exec-same");
  json doc{{"name", "same"},
           {"system", {{"levels", {"fx-faulty-unforkable"}}, {"specification", {{"formula", "always (y > 0)"}}}}},
           {"space", {{"params", {{"y", json::object()}}}, {"fixed", {{"mode", 0.5}}}}},
           {"method", {{"name", "bo"}, {"acquisition", "ei"}}},
           {"initial", {{"points", {4}}}},
           {"budget", {{"iterations", 6}}},
           {"seeds", {4}}};
  const auto journal_of = [](const fs::path &out) { return out / "runs" / "bo" / "seed-4" / "journal.jsonl"; };
  const std::string exec_file = mfal::test::write_file(dir, "exec.json", doc.dump());
  doc["evaluation"] = {{"isolation", "in-process"}};
  const std::string in_process_file = mfal::test::write_file(dir, "in-process.json", doc.dump());
  const auto in = mfal_cli({"run", in_process_file, "--out", (dir / "in").string(), "--quiet"});
  ASSERT_EQ(in.exit_code, 0) << in.err;
  const auto r = mfal_cli({"run", exec_file, "--out", (dir / "exec").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto reference = evaluations(journal_of(dir / "in"));
  ASSERT_EQ(reference.size(), 10u);
  EXPECT_EQ(evaluations(journal_of(dir / "exec")), reference);

  // Cut the exec'ed run's journal after its header and 5 evaluations (as a kill would), resume it.
  std::vector<std::string> kept;
  {
    std::ifstream in(journal_of(dir / "exec"));
    for (std::string line; std::getline(in, line) && kept.size() < 6;) kept.push_back(line);
  }
  {
    std::ofstream cut(journal_of(dir / "exec"), std::ios::trunc);
    for (const auto &line : kept) cut << line << "\n";
  }
  ASSERT_EQ(evaluations(journal_of(dir / "exec")).size(), 5u);
  const auto resumed = mfal_cli({"run", exec_file, "--out", (dir / "exec").string(), "--resume", "--quiet"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(evaluations(journal_of(dir / "exec")), reference);
}

// Runs `doc` (a random search on fx-faulty-slow, seed 2) once whole, once
// stopped by SIGINT once two evaluations are in and the third is running,
// then resumes the stopped one. Checks that mfal exits within a second with
// 130 and its message, leaves a journal of whole lines that the whole run's
// begins with, and that --resume ends with the whole run's journal and
// summary. The whole run goes on beside the stopped one (both sleep through
// their evaluations; neither sees the other's folder).
void expect_sigint_stops_and_resume_completes(const fs::path &dir, const json &doc, size_t evaluations_in_all) {
  const std::string file = mfal::test::write_file(dir, "slow.json", doc.dump());
  const auto journal_of = [](const fs::path &out) { return out / "runs" / "random" / "seed-2" / "journal.jsonl"; };
  const auto whole = dir / "whole", stopped = dir / "stopped";

  ::setenv("MFAL_PLUGIN_PATH", MFAL_EVALUATION_FIXTURE_DIR, 1);
  const pid_t pid = mfal::test::start_process({MFAL_BINARY, "run", file, "--out", stopped.string(), "--quiet"}, "/dev/null",
                                              (dir / "stopped.err").string());
  ::unsetenv("MFAL_PLUGIN_PATH");
  ASSERT_GT(pid, 0);
  // Started once the environment is ours again: no setenv while it spawns.
  auto whole_run = std::async(std::launch::async, [&] { return mfal_cli({"run", file, "--out", whole.string(), "--quiet"}); });
  const auto count_lines = [&] {
    std::ifstream in(journal_of(stopped));
    size_t n = 0;
    for (std::string line; std::getline(in, line);) n += line.find("\"type\":\"evaluation\"") != std::string::npos;
    return n;
  };
  for (int i = 0; i < 2000 && count_lines() < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_GE(count_lines(), 2u);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto sent = std::chrono::steady_clock::now();
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  EXPECT_LT(seconds, 1.0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  std::stringstream err;
  err << std::ifstream(dir / "stopped.err").rdbuf();
  EXPECT_NE(err.str().find("mfal: stopping: the runs end at their next evaluation boundary"), std::string::npos)
      << err.str();
  EXPECT_NE(err.str().find("mfal: interrupted: the journals hold every evaluation that finished; `mfal run " + file +
                           " --out " + stopped.string() + " --resume` continues the runs\n"),
            std::string::npos)
      << err.str();
  EXPECT_FALSE(fs::exists(stopped / "summary.json"));
  const auto whole_result = whole_run.get();
  ASSERT_EQ(whole_result.exit_code, 0) << whole_result.err;
  const auto reference = evaluations(journal_of(whole));
  ASSERT_EQ(reference.size(), evaluations_in_all);
  const auto partial = evaluations(journal_of(stopped));  // every line whole (journal() parses each)
  ASSERT_GE(partial.size(), 2u);
  ASSERT_LT(partial.size(), reference.size());
  EXPECT_EQ(partial, std::vector<json>(reference.begin(), reference.begin() + static_cast<long>(partial.size())));

  const auto resumed = mfal_cli({"run", file, "--out", stopped.string(), "--resume", "--quiet"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(evaluations(journal_of(stopped)), reference);
  const auto runs_without_times = [](const fs::path &out) {
    json runs = json::parse(std::ifstream(out / "summary.json")).at("runs");
    for (auto &run : runs) run.erase("time");
    return runs;
  };
  EXPECT_EQ(runs_without_times(stopped), runs_without_times(whole));
  std::cout << "stopped " << seconds << " s after SIGINT, " << partial.size() << " of " << reference.size()
            << " evaluations in\n";
}

json slow_campaign(int initial, int iterations) {
  return {{"name", "slow"},
          {"system", {{"levels", {"fx-faulty-slow"}}, {"specification", {{"formula", "always (y > 0)"}}}}},
          {"space", {{"params", {{"y", json::object()}}}, {"fixed", {{"mode", 0.5}}}}},
          {"method", {{"name", "random"}}},
          {"initial", {{"points", {initial}}}},
          {"budget", {{"iterations", iterations}}},
          {"seeds", {2}}};
}

// Ctrl-C (SIGINT) stops a run within a second while an evaluation runs in
// its worker (0.45 s each): the worker is abandoned. The stop lands in the
// design; the resumed run ends it and makes the one iteration.
TEST(Interrupt, SigintStopsARunWithinASecondAndResumeEndsAsIfItNeverStopped) {
  expect_sigint_stops_and_resume_completes(mfal::test::scratch_dir("faulty-interrupt"), slow_campaign(3, 1), 4);
}

// In this process an episode (1.5 s: 3 steps of 0.5 s) stops at its next step.
TEST(Interrupt, AnEpisodeInThisProcessStopsAtItsNextStep) {
  json doc = slow_campaign(2, 1);
  doc["system"]["levels"] = {{{"simulator", "fx-faulty-slow"}, {"config", {{"step_seconds", 0.5}}}}};
  doc["evaluation"] = {{"isolation", "in-process"}};
  expect_sigint_stops_and_resume_completes(mfal::test::scratch_dir("faulty-interrupt-in-process"), doc, 3);
}

TEST(ResultsFolderLock, SecondRunOnAFolderInUseIsRefusedNamingTheHolder) {
  const auto dir = mfal::test::scratch_dir("faulty-lock");
  const auto out = dir / "out";
  // Every evaluation hangs until its 1 s timeout: the first run holds the folder for seconds.
  json doc{{"name", "hang"},
           {"system", {{"levels", {"fx-faulty"}}, {"specification", {{"formula", "always (y > 0)"}}}}},
           {"space", {{"params", {{"y", json::object()}}}, {"fixed", {{"mode", 6.5}}}}},
           {"method", {{"name", "random"}}},
           {"initial", {{"points", {2}}}},
           {"budget", {{"iterations", 1}}},
           {"evaluation", {{"timeout", 1}}}};
  const std::string file = mfal::test::write_file(dir, "hang.json", doc.dump());
  std::thread first_run([&] {
    const auto r = mfal_cli({"run", file, "--out", out.string(), "--quiet"});
    EXPECT_EQ(r.exit_code, 3) << r.err;  // complete, with every evaluation timed out
  });
  // Wait until the first run holds the lock (its note names it).
  std::string holder;
  for (int i = 0; i < 200 && holder.find(" UTC") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::ifstream in(out / ".lock");
    std::getline(in, holder);
  }
  ASSERT_NE(holder.find(" UTC"), std::string::npos) << holder;
  for (const std::vector<std::string> &extra : {std::vector<std::string>{}, std::vector<std::string>{"--resume"}}) {
    std::vector<std::string> args{"run", file, "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto second = mfal_cli(args);
    EXPECT_EQ(second.exit_code, 2) << second.err;
    EXPECT_NE(second.err.find("in use by another mfal run (" + holder), std::string::npos) << second.err;
  }
  first_run.join();
  // Once the first run is done the folder is free again: --resume completes (nothing left to run).
  const auto again = mfal_cli({"run", file, "--out", out.string(), "--resume", "--quiet"});
  EXPECT_EQ(again.exit_code, 3) << again.err;  // still nothing that succeeded
}

}  // namespace
}  // namespace mfal::evaluation::test
