// Hostile plugins against `mfal run` (fixture fx-hostile, one manifest per
// act): a message that is not UTF-8, a segfault in create(), a hang with
// the default settings, a forked child, a kill from outside, a frame over
// the protocol's limit; and acquisitions (fx-hostile-acquisition) that hang,
// crash or exit. Each costs at most its evaluation or proposal, never mfal,
// and never silently.
#include "hostile.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <future>
#include <optional>
#include <sstream>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

namespace mfal::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Runs mfal in the background with `env` set, waiting at most `limit`
// seconds (then it is killed and the result says so: exit code -2).
// `while_running` is called every 50 ms with mfal's pid.
ProcessResult run_with_limit(const std::vector<std::string> &args, const std::map<std::string, std::string> &env,
                             double limit, const std::function<void(pid_t)> &while_running = {}) {
  for (const auto &[k, v] : env) ::setenv(k.c_str(), v.c_str(), 1);
  ::setenv("MFAL_PLUGIN_PATH", MFAL_HOSTILE_FIXTURE_DIR, 1);
  const auto dir = scratch_dir("hostile-bg");
  std::vector<std::string> argv{MFAL_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  const pid_t pid = start_process(argv, (dir / "out").string(), (dir / "err").string());
  for (const auto &[k, v] : env) ::unsetenv(k.c_str());
  ::unsetenv("MFAL_PLUGIN_PATH");
  ProcessResult r;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit);
  int status = 0;
  bool done = false;
  while (!done && std::chrono::steady_clock::now() < until) {
    done = ::waitpid(pid, &status, WNOHANG) == pid;
    if (!done) {
      if (while_running) while_running(pid);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  if (!done) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
  }
  r.exit_code = !done ? -2 : WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::stringstream out, err;
  out << std::ifstream(dir / "out").rdbuf();
  err << std::ifstream(dir / "err").rdbuf();
  r.out = out.str();
  r.err = err.str();
  return r;
}

std::string write_campaign(const fs::path &dir, const json &doc) { return write_file(dir, "c.json", doc.dump()); }

TEST(HostilePlugins, AnErrorTextThatIsNotUtf8IsAFailedEvaluation) {
  for (const json &evaluation : {json{{"isolation", "in-process"}}, json::object()}) {
    const auto dir = scratch_dir("hostile-utf8");
    const auto out = dir / "out";
    const auto file = write_campaign(dir, hostile_campaign("fx-hostile-bad-utf8", evaluation));
    const auto r = hostile_cli({"run", file, "--out", out.string(), "--quiet"});
    // Every evaluation failed: the results are written and the exit code says so (3).
    ASSERT_EQ(r.exit_code, 3) << evaluation << r.err;
    const auto lines = evaluation_lines(out);
    ASSERT_EQ(lines.size(), 5u);
    for (const auto &j : lines) {
      EXPECT_EQ(j.at("failure").at("reason"), "plugin-error");
      // The bytes that are not UTF-8 are spelled out; the valid text is kept.
      EXPECT_NE(j.at("failure").at("message").get<std::string>().find(R"(bad bytes \xff\xfe\xc3( in message)"),
                std::string::npos)
          << j.dump();
    }
    EXPECT_NO_THROW(json::parse(std::ifstream(out / "summary.json")));
    // And a resume of the finished run reads it all back.
    const auto again = hostile_cli({"run", file, "--out", out.string(), "--resume", "--quiet"});
    EXPECT_EQ(again.exit_code, 3) << again.err;
  }
}

TEST(HostilePlugins, ACrashInCreateIsAMessageNotADeadMfal) {
  const auto dir = scratch_dir("hostile-create");
  const auto file = write_campaign(dir, hostile_campaign("fx-hostile-crash-create", json::object()));
  for (const std::vector<std::string> &args :
       {std::vector<std::string>{"run", file, "--out", (dir / "out").string(), "--quiet"},
        std::vector<std::string>{"validate", file}}) {
    const auto r = hostile_cli(args);
    EXPECT_EQ(r.exit_code, 1) << args[0] << ": " << r.err;  // not killed by the signal
    EXPECT_NE(r.err.find("a plugin crashed while it was being created (fx-hostile-crash-create, stl)"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("signal 11"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out" / "campaign.json"));
  // An acquisition's create() too, in a proposal worker's setup, before mfal's own process creates it.
  json bo = hostile_campaign("fx-hostile-calm", json::object());
  bo["method"] = {{"name", "bo"}, {"acquisition", "fx-hostile-acquisition-crash-create"}};
  const auto acquisition = write_file(dir, "bo.json", bo.dump());
  for (const std::vector<std::string> &args :
       {std::vector<std::string>{"run", acquisition, "--out", (dir / "bo").string(), "--quiet"},
        std::vector<std::string>{"validate", acquisition}}) {
    const auto r = hostile_cli(args);
    EXPECT_EQ(r.exit_code, 1) << args[0] << ": " << r.err;
    EXPECT_NE(r.err.find("a plugin crashed while it was being created (fx-hostile-acquisition-crash-create): "),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("signal 11"), std::string::npos) << r.err;
  }
}

TEST(HostilePlugins, AHangWithTheDefaultSettingsTimesOutAndIsReported) {
  const auto dir = scratch_dir("hostile-hang");
  const auto out = dir / "out";
  // No evaluation.timeout: the deadline comes from the first three evaluations (milliseconds): the floor, 10 s.
  const auto file = write_campaign(dir, hostile_campaign("fx-hostile-hang-late", json::object()));
  const auto r = run_with_limit({"run", file, "--out", out.string(), "--quiet"}, {}, 60.0);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = evaluation_lines(out);
  ASSERT_EQ(lines.size(), 5u);
  int timeouts = 0;
  for (const auto &j : lines)
    if (j.at("status") == "failed") {
      ++timeouts;
      EXPECT_EQ(j.at("failure").at("reason"), "timeout");
      EXPECT_NE(j.at("failure").at("message").get<std::string>().find(
                    "evaluation timeout of 10 s (derived from the level's first evaluations)"),
                std::string::npos)
          << j.dump();
      EXPECT_GE(j.at("wall_time").get<double>(), 10.0);
      EXPECT_LT(j.at("wall_time").get<double>(), 20.0);
    }
  EXPECT_EQ(timeouts, 1);  // the fourth; the fifth ran on a fresh worker
  // The long evaluation had a line while it ran (at half its deadline).
  EXPECT_NE(r.err.find("has been running for 5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("it is stopped after 10 s (evaluation.timeout)"), std::string::npos) << r.err;
  // The replays after the run (on the worker the fifth evaluation had: its
  // fourth task hangs) meet the deadline the run derived, not ten minutes:
  // one trace is lost, and its entry says why.
  int lost = 0;
  for (const auto &t : json::parse(std::ifstream(out / "counterexample_traces.json")))
    if (t.contains("replay_failure")) {
      ++lost;
      EXPECT_NE(t.at("replay_failure").at("message").get<std::string>().find(
                    "no result within the evaluation timeout of 10 s (derived from the level's first evaluations)"),
                std::string::npos)
          << t.dump();
    } else {
      EXPECT_EQ(t.at("replayed_robustness"), t.at("robustness"));
    }
  EXPECT_EQ(lost, 1);

  // "timeout": null still means no deadline (checked on the schema and the parser: a run would hang).
  const auto none = write_campaign(dir, hostile_campaign("fx-hostile-hang-late", {{"timeout", nullptr}}));
  EXPECT_EQ(hostile_cli({"validate", none}).exit_code, 0);
}

// Processes whose command line is mfal-worker's with `parent` as its argument.
std::vector<pid_t> workers_of(pid_t parent) {
  std::vector<pid_t> out;
  for (const auto &entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(entry.path() / "cmdline", std::ios::binary);
    std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<std::string> argv;
    for (size_t at = 0; at < cmdline.size();) {
      const size_t end = cmdline.find('\0', at);
      argv.push_back(cmdline.substr(at, end - at));
      at = end == std::string::npos ? cmdline.size() : end + 1;
    }
    if (argv.size() == 2 && fs::path(argv[0]).filename() == "mfal-worker" && argv[1] == std::to_string(parent))
      out.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return out;
}

TEST(HostilePlugins, WhatAPluginForksEndsWithTheCampaign) {
  const auto dir = scratch_dir("hostile-fork");
  const auto file = write_campaign(dir, hostile_campaign("fx-hostile-fork", json::object()));
  pid_t mfal = -1;
  const auto r = run_with_limit({"run", file, "--out", (dir / "out").string(), "--quiet"}, {}, 60.0,
                                [&](pid_t pid) { mfal = pid; });
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(evaluation_lines(dir / "out").size(), 5u);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto left = workers_of(mfal);
  for (pid_t p : left) ::kill(p, SIGKILL);  // do not leave them to the next test
  EXPECT_TRUE(left.empty()) << left.size() << " forked children of the workers outlived the campaign";
}

TEST(HostilePlugins, AKillFromOutsideIsRetriedOnceWithARecord) {
  const auto dir = scratch_dir("hostile-killed");
  const auto marker = dir / "marker";
  const auto file = write_campaign(dir, hostile_campaign("fx-hostile-killed-once", json::object()));
  bool killed = false;
  const auto r = run_with_limit({"run", file, "--out", (dir / "out").string(), "--quiet"},
                                {{"MFAL_FX_MARKER", marker.string()}}, 60.0, [&](pid_t) {
                                  std::ifstream in(marker);
                                  pid_t worker = 0;
                                  if (!killed && in >> worker && worker > 0) killed = ::kill(worker, SIGKILL) == 0;
                                });
  ASSERT_TRUE(killed);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = evaluation_lines(dir / "out");
  ASSERT_EQ(lines.size(), 5u);
  int retried = 0;
  for (const auto &j : lines) {
    EXPECT_EQ(j.at("status"), "ok") << j.dump();
    if (j.contains("retried")) {
      ++retried;
      EXPECT_NE(j.at("retried").get<std::string>().find("killed by signal 9"), std::string::npos) << j.dump();
    }
  }
  EXPECT_EQ(retried, 1);
  EXPECT_NE(r.err.find("the evaluation was run again on a fresh worker process"), std::string::npos) << r.err;

  // The same results as a run nobody interrupted (the marker exists: the plugin behaves).
  const auto calm = run_with_limit({"run", file, "--out", (dir / "calm").string(), "--quiet"},
                                   {{"MFAL_FX_MARKER", marker.string()}}, 60.0);
  ASSERT_EQ(calm.exit_code, 0) << calm.err;
  const auto expected = evaluation_lines(dir / "calm");
  ASSERT_EQ(expected.size(), lines.size());
  for (size_t i = 0; i < lines.size(); ++i) {
    EXPECT_EQ(lines[i].at("x"), expected[i].at("x"));
    EXPECT_EQ(lines[i].at("robustness"), expected[i].at("robustness"));
  }
}

TEST(HostilePlugins, AFrameOverTheLimitIsNamedNotCalledASignal) {
  const auto dir = scratch_dir("hostile-frame");
  const auto out = dir / "out";
  const auto r = hostile_cli({"run", write_campaign(dir, hostile_campaign("fx-hostile-big-frame", json::object())),
                              "--out", out.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 3) << r.err;  // every evaluation failed
  for (const auto &j : evaluation_lines(out)) {
    EXPECT_EQ(j.at("failure").at("reason"), "crash");
    const std::string message = j.at("failure").at("message");
    EXPECT_NE(message.find("sent a frame longer than the protocol allows"), std::string::npos) << message;
    // Not reported as a death by signal (the call's name, "signals", may appear).
    EXPECT_EQ(message.find("killed by signal"), std::string::npos) << message;
  }
}

TEST(HostilePlugins, AnAcquisitionThatHangsMeetsItsDeadlineWithAMessage) {
  const auto dir = scratch_dir("hostile-acquisition");
  const auto out = dir / "out";
  json doc = hostile_campaign("fx-hostile-calm", {{"isolation", "in-process"}, {"proposal_timeout", 2}});
  doc["method"] = {{"name", "bo"}, {"acquisition", "fx-hostile-acquisition-hang"}};
  const auto file = write_campaign(dir, doc);
  const auto started = std::chrono::steady_clock::now();
  const auto r = run_with_limit({"run", file, "--out", out.string(), "--quiet"}, {}, 60.0);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(r.exit_code, 1) << r.err;  // not -2: it did not hang until the test's limit
  EXPECT_LT(took, 20.0);
  EXPECT_NE(r.err.find("a proposal (acquisition 'fx-hostile-acquisition-hang') has been running for 1 s"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("did not finish within 2 s (evaluation.proposal_timeout)"), std::string::npos) << r.err;
  // The initial design is in the journal, for --resume.
  EXPECT_EQ(evaluation_lines(out, "bo").size(), 3u);
}

TEST(HostilePlugins, AnAcquisitionThatCrashesExitsOrHangsInItsWorkerCostsThatProposal) {
  // With worker isolation (the default) the proposals run in a worker process.
  // The hang waits out its deadline on each of its two proposals, so it has
  // a shorter one; a crash or an exit must be met before its deadline.
  const std::map<std::string, std::string> expected{
      {"crash", "the worker process was killed by signal 11"},
      {"exit", "the worker process exited with status 7"},
      {"hang", "no proposal within 0.75 s (evaluation.proposal_timeout); the worker process was killed"}};
  for (const auto &[fault, why] : expected) {
    const auto dir = scratch_dir("hostile-acquisition-" + fault);
    const auto out = dir / "out";
    json doc = hostile_campaign("fx-hostile-calm", {{"proposal_timeout", fault == "hang" ? 0.75 : 1.5}});
    doc["method"] = {{"name", "bo"}, {"acquisition", "fx-hostile-acquisition-" + fault}};
    const auto started = std::chrono::steady_clock::now();
    // Not --quiet: the failed proposals are said on stderr.
    const auto r = run_with_limit({"run", write_campaign(dir, doc), "--out", out.string()}, {}, 60.0);
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    ASSERT_EQ(r.exit_code, 0) << fault << ": " << r.err;  // the campaign ran to its end
    const auto lines = evaluation_lines(out, "bo");
    ASSERT_EQ(lines.size(), 5u) << fault;
    for (const auto &j : lines) {
      if (j.at("phase") != "search") continue;
      // The engine's fallback, a uniform point on the top level, was evaluated, and the journal says why.
      EXPECT_EQ(j.at("status"), "ok") << j;
      const std::string failure = j.value("proposal_failure", std::string());
      EXPECT_NE(failure.find("the acquisition 'fx-hostile-acquisition-" + fault + "' (in its worker process): " + why),
                std::string::npos)
          << failure;
      if (fault != "exit") EXPECT_NE(failure.find("in prepare"), std::string::npos) << failure;  // the plugin call
    }
    EXPECT_NE(r.err.find("the proposal failed"), std::string::npos) << r.err;
    if (fault == "hang") {
      EXPECT_LT(took, 30.0);
      EXPECT_NE(r.err.find("has been running for"), std::string::npos) << r.err;
    }
  }
}

// Runs campaign `doc` (bo, `points` initial points, one search iteration)
// with Ctrl-C (SIGINT) 0.3 s into the proposal (once the initial design is
// in the journal), and once to its end beside the resume: mfal must exit 130
// within a second, the journal hold the initial design and nothing of the
// proposal, no results be written, and --resume end with the journal of
// the run that was never stopped.
void expect_sigint_during_the_proposal_stops_promptly(const std::string &name, const json &doc, size_t points) {
  const auto dir = scratch_dir(name);
  const auto file = write_campaign(dir, doc);
  const auto without_times = [](std::vector<json> lines) {
    for (auto &j : lines)
      for (const char *k : {"wall_time", "fit_time", "acq_time", "crc"}) j.erase(k);
    return lines;
  };
  const auto stopped = dir / "stopped";
  const auto journal = stopped / "runs" / "bo" / "seed-0" / "journal.jsonl";
  std::optional<std::chrono::steady_clock::time_point> sent;
  const auto r = run_with_limit({"run", file, "--out", stopped.string(), "--quiet"}, {}, 60.0, [&](pid_t pid) {
    if (sent) return;
    std::ifstream in(journal);
    size_t evaluations = 0;
    for (std::string line; std::getline(in, line);) evaluations += line.find("\"type\":\"evaluation\"") != std::string::npos;
    if (evaluations < points) return;
    // The initial design is in: the proposal has begun.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ASSERT_EQ(::kill(pid, SIGINT), 0);
    sent = std::chrono::steady_clock::now();
  });
  ASSERT_TRUE(sent.has_value()) << r.err;
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - *sent).count();
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_LT(took, 1.0);  // run_with_limit looks every 50 ms
  EXPECT_FALSE(fs::exists(stopped / "summary.json"));
  const auto partial = without_times(evaluation_lines(stopped, "bo"));
  // The run never stopped goes on beside the resumed one; run_with_limit's
  // setenv is over by now.
  auto whole_run = std::async(std::launch::async,
                              [&] { return hostile_cli({"run", file, "--out", (dir / "whole").string(), "--quiet"}); });
  const auto resumed = hostile_cli({"run", file, "--out", stopped.string(), "--resume", "--quiet"});
  const auto whole = whole_run.get();
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const auto reference = without_times(evaluation_lines(dir / "whole", "bo"));
  ASSERT_EQ(reference.size(), points + 1);
  EXPECT_EQ(partial, std::vector<json>(reference.begin(), reference.begin() + static_cast<long>(points)));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(without_times(evaluation_lines(stopped, "bo")), reference);
  for (const auto &j : reference) EXPECT_FALSE(j.contains("proposal_failure")) << j;
}

// A proposal in its worker process: an acquisition whose prepare takes 2 s
// (like a long model fit); the proposal worker is killed.
TEST(HostilePlugins, SigintDuringAProposalInItsWorkerStopsPromptlyAndResumeRepeatsTheRun) {
  json doc = hostile_campaign("fx-hostile-calm", json::object(), 3, 1);
  doc["method"] = {{"name", "bo"}, {"acquisition", "fx-hostile-acquisition-slow"}};
  expect_sigint_during_the_proposal_stops_promptly("hostile-slow-proposal", doc, 3);
}

// A model fit in mfal's own process: 500 observations and 24 optimised
// starts make a fit of 3 s of CPU (4.3 s on a loaded machine; a Ctrl-C
// waited 1.2 s for the end of one 60 % as long), which the stop request
// breaks off between two evaluations of its objective.
TEST(HostilePlugins, SigintDuringAnInProcessModelFitStopsPromptlyAndResumeRepeatsTheRun) {
  constexpr int kPoints = 500;
  json doc = hostile_campaign("fx-hostile-calm", {{"isolation", "in-process"}}, kPoints, 1);
  doc["method"] = {{"name", "bo"}, {"acquisition", "lcb"}};
  doc["model"] = {{"restarts", 24}, {"approximation", "exact"}};
  expect_sigint_during_the_proposal_stops_promptly("hostile-long-fit", doc, kPoints);
}

// The acquisition search in mfal's own process: 150 observations (a fit of
// 0.06 s of CPU) and entropy search's local searches from 10,000
// candidates make a search of 1.6-2 s of CPU (8 s on a loaded machine),
// which the stop request breaks off between two calls of the acquisition
// (without it, a Ctrl-C waited for the search's end).
TEST(HostilePlugins, SigintDuringAnInProcessAcquisitionSearchStopsPromptlyAndResumeRepeatsTheRun) {
  constexpr int kPoints = 150;
  json doc = hostile_campaign("fx-hostile-calm", {{"isolation", "in-process"}}, kPoints, 1);
  doc["method"] = {{"name", "bo"},
                   {"acquisition", "entropy-search"},
                   {"optimizer", {{"candidates", 10000}, {"starts", 10000}}}};
  doc["model"] = {{"approximation", "exact"}};
  expect_sigint_during_the_proposal_stops_promptly("hostile-long-search", doc, kPoints);
}

}  // namespace
}  // namespace mfal::test
