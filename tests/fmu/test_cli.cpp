// The command line over FMUs: `mfal fmu inspect` lists an FMU and writes a
// manifest that `mfal simulate` runs with no code; an FMU that crashes or
// hangs in doStep costs one evaluation each (worker processes, the
// campaign's timeout) and the campaign runs to its end; the example
// campaign falsifies the plant FMU under an MLP controller on two levels.
#include "csv.hpp"
#include "process.hpp"
#include "scratch.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace mfal::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

ProcessResult mfal(const std::vector<std::string> &args, const std::map<std::string, std::optional<std::string>> &env = {}) {
  std::vector<std::string> argv{MFAL_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_process(argv, env);
}

json read_json(const fs::path &file) {
  std::ifstream in(file);
  return json::parse(in);
}

const std::string plant2 = std::string(MFAL_PLUGIN_DIR) + "/fmu/models/plant-fmi2.fmu";

TEST(FmuInspect, ListsVariablesAndWritesAManifestThatRuns) {
  const fs::path dir = scratch_dir("fmu-inspect");
  const fs::path manifest = dir / "my-plant.plugin.json";
  const ProcessResult r = mfal({"fmu", "inspect", plant2, "--manifest", manifest.string(), "--id", "my-plant"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json out = json::parse(r.out);
  EXPECT_EQ(out.at("fmi_version"), "2.0");
  EXPECT_EQ(out.at("model_name"), "Plant");
  EXPECT_EQ(out.at("binary"), "binaries/linux64/plant.so");
  EXPECT_EQ(out.at("binary_present"), true);
  EXPECT_EQ(out.at("default_experiment").at("stop_time"), 5.0);
  EXPECT_EQ(out.at("co_simulation").at("canHandleVariableCommunicationStepSize"), "true");
  std::map<std::string, json> vars;
  for (const auto &v : out.at("variables")) vars[v.at("name")] = v;
  ASSERT_EQ(vars.size(), 6u);
  EXPECT_EQ(vars.at("u").at("causality"), "input");
  EXPECT_EQ(vars.at("x").at("causality"), "output");
  EXPECT_EQ(vars.at("tau").at("causality"), "parameter");
  EXPECT_EQ(vars.at("tau").at("start"), 1.0);
  EXPECT_EQ(vars.at("tau").at("min"), 0.01);
  EXPECT_EQ(vars.at("time").at("settable_start"), false);

  const json m = read_json(manifest);
  EXPECT_EQ(m.at("id"), "my-plant");
  EXPECT_EQ(m.at("config").at("fmu"), fs::relative(plant2, dir).string());
  EXPECT_EQ(m.at("config").at("params").size(), 3u);  // tau, k, d
  EXPECT_EQ(m.at("config").at("inputs").at(0).at("name"), "u");
  EXPECT_EQ(m.at("config").at("outputs"), json::array({"x"}));
  // It declares the plugin's config, so a misspelt key in a campaign's
  // override is refused by validate before anything runs.
  EXPECT_EQ(m.at("config_schema"), fs::canonical(std::string(MFAL_PLUGIN_DIR) + "/fmu/fmu.config.schema.json").string());
  const json typo = {{"system",
                      {{"levels", {{{"simulator", "my-plant"}, {"config", {{"stop_tme", 4.0}}}}}},
                       {"specification", {{"formula", "always (x <= 2)"}}}}},
                     {"method", {{"name", "random"}}},
                     {"budget", {{"iterations", 1}}},
                     {"seeds", 1},
                     {"plugins", {dir.string()}}};
  const std::string typo_file = write_file(dir, "typo.json", typo.dump());
  const ProcessResult refused = mfal({"validate", typo_file});
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find(typo_file + ": /system/levels/0/config: plugin 'my-plant' (" + manifest.string() +
                             "): config /stop_tme: unknown property; did you mean 'stop_time'?"),
            std::string::npos)
      << refused.err;

  // The written manifest runs as it is: u = 1 from x = 0 with tau 2, k 0.5, d 0.
  write_file(dir, "actions.json", "[[1.0],[1.0],[1.0],[1.0]]");
  const ProcessResult sim = mfal({"simulate", "--simulator", "my-plant", "--param", "tau=2", "--param", "k=0.5",
                                  "--param", "d=0", "--steps", "4", "--actions", (dir / "actions.json").string()},
                                 {{"MFAL_PLUGIN_PATH", dir.string()}});
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  EXPECT_EQ(sim.err, "");  // nothing logged: every call in its place (the model logs an illegal sequence)
  const json trace = json::parse(sim.out);
  const auto &obs = trace.at("observations");
  ASSERT_EQ(obs.size(), 5u);
  for (size_t k = 0; k < obs.size(); ++k)
    EXPECT_NEAR(obs[k][0].get<double>(), 0.5 * (1 - std::exp(-0.1 * static_cast<double>(k) / 2)), 1e-12);

  // Bad input: exit 2 naming the file; an existing manifest is not replaced.
  const ProcessResult again = mfal({"fmu", "inspect", plant2, "--manifest", manifest.string()});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("exists"), std::string::npos) << again.err;
  write_file(dir, "bad.fmu", "not a zip");
  const ProcessResult bad = mfal({"fmu", "inspect", (dir / "bad.fmu").string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("bad.fmu: not a valid zip archive"), std::string::npos) << bad.err;
  fs::remove_all(dir);
}

// A random search over `rate` on the faulty FMU with `fault` fixed.
std::string faulty_campaign(const fs::path &dir, int version, int fault, const json &evaluation,
                            const fs::path &unpack = {}) {
  const json level = {{"simulator", "fmu-vanderpol"},
                      {"config", {{"fmu", std::string(MFAL_FMU_FIXTURE_DIR) + "/faulty-fmi" + std::to_string(version) + ".fmu"},
                                  {"params", {{{"name", "rate"}}}},
                                  {"start", {{"fault", fault}, {"fault_time", 0.25}}}}}};
  json level_with_folder = level;
  if (!unpack.empty()) level_with_folder["config"]["unpack"] = {{"folder", unpack.string()}};
  const json doc = {{"name", "faulty-fmu"},
                    {"system", {{"levels", {level_with_folder}}, {"specification", {{"formula", "always (x <= 100)"}}}}},
                    {"method", {{"name", "random"}}},
                    {"initial", {{"points", {2}}}},
                    {"budget", {{"iterations", 1}}},
                    {"seeds", 1},
                    {"evaluation", evaluation}};
  return write_file(dir, "faulty.json", doc.dump());
}

std::map<std::string, int> failure_reasons(const fs::path &out) {
  std::map<std::string, int> reasons;
  std::ifstream in(out / "runs" / "random" / "seed-0" / "journal.jsonl");
  for (std::string line; std::getline(in, line);) {
    const json j = json::parse(line);
    if (j.at("type") == "evaluation" && j.at("status") == "failed") {
      ++reasons[j.at("failure").at("reason")];
      EXPECT_FALSE(j.at("failure").at("message").get<std::string>().empty());
    }
  }
  return reasons;
}

// An FMU input driven by an input signal from the command line: the plant's
// u held at 0.8 for 2.5 s and -0.6 after (two control points over 5 s),
// against the closed-form response of tau x' = -x + u from x(0) = 0.
TEST(FmuSimulate, AnInputSignalFromTheCommandLineDrivesTheFmu) {
  const ProcessResult r = mfal({"simulate", "--simulator", "fmu-plant-signal", "--param", "x=0", "--input", "u=0.8,-0.6"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json t = json::parse(r.out);
  ASSERT_EQ(t.at("input_names"), json({"u"}));
  const auto &rows = t.at("signal_values");
  ASSERT_EQ(rows.size(), 101u);
  for (size_t k = 0; k < rows.size(); ++k) {
    const double time = 0.05 * static_cast<double>(k);
    const double at_switch = 0.8 * (1 - std::exp(-2.5));
    const double x = time <= 2.5 ? 0.8 * (1 - std::exp(-time)) : -0.6 + (at_switch + 0.6) * std::exp(-(time - 2.5));
    EXPECT_NEAR(rows[k][0].get<double>(), x, 1e-12) << "t " << time;
    EXPECT_EQ(t.at("inputs")[k][0].get<double>(), time < 2.5 - 1e-9 ? 0.8 : -0.6) << "t " << time;
  }
}

TEST(FmuFaultsInCampaigns, ACrashOrAHangInDoStepCostsOneEvaluation) {
  const fs::path dir = scratch_dir("fmu-faults");
  for (int version : {2, 3}) {
    const fs::path crash_out = dir / ("crash" + std::to_string(version)), unpack = dir / ("unpack" + std::to_string(version));
    fs::create_directories(unpack);
    const ProcessResult crash =
        mfal({"run", faulty_campaign(dir, version, 5, json::object(), unpack), "--out", crash_out.string()});
    // Every evaluation failed: the run finishes, writes its results and exits 3.
    ASSERT_EQ(crash.exit_code, 3) << crash.err;
    EXPECT_EQ(failure_reasons(crash_out), (std::map<std::string, int>{{"crash", 3}})) << crash.err;
    // A crashed worker cannot remove its unpack folder; the next worker's
    // create removes it, so at most the last one is left.
    const auto left = std::distance(fs::directory_iterator(unpack), fs::directory_iterator{});
    EXPECT_LE(left, 1) << unpack;

    const fs::path hang_out = dir / ("hang" + std::to_string(version));
    const ProcessResult hang =
        mfal({"run", faulty_campaign(dir, version, 6, {{"timeout", 0.5}}, unpack), "--out", hang_out.string()});
    ASSERT_EQ(hang.exit_code, 3) << hang.err;
    EXPECT_EQ(failure_reasons(hang_out), (std::map<std::string, int>{{"timeout", 3}})) << hang.err;
  }
  // A Discard fails the step as a numerical failure (reason non-finite, the
  // host's for MFAL_ERR_NUMERICAL) whose record keeps what the FMU logged.
  const fs::path discard_out = dir / "discard";
  ASSERT_EQ(mfal({"run", faulty_campaign(dir, 3, 2, json::object(), dir / "unpack3"), "--out", discard_out.string()})
                .exit_code,
            3);
  EXPECT_EQ(failure_reasons(discard_out), (std::map<std::string, int>{{"non-finite", 3}}));
  std::ifstream in(discard_out / "runs" / "random" / "seed-0" / "journal.jsonl");
  bool logged = false;
  for (std::string line; std::getline(in, line);)
    logged = logged || line.find("step size too large for the solver") != std::string::npos;
  EXPECT_TRUE(logged);
  fs::remove_all(dir);
}

// always[2s,5s] (abs(x) <= 0.4) on the plant (tau 1) under u = clamp(-2 x, -1, 1) held for h.
double closed_loop_robustness(double x, double d, double k, double h) {
  double rho = INFINITY;
  const long n = std::lround(5.0 / h);
  for (long i = 0; i <= n; ++i) {
    if (static_cast<double>(i) * h >= 2.0 - 1e-9) rho = std::min(rho, 0.4 - std::fabs(x));
    const double u = std::clamp(-2 * x, -1.0, 1.0), settled = k * u + d;
    x = settled + (x - settled) * std::exp(-h);
  }
  return rho;
}

TEST(FmuCampaign, FalsifiesThePlantUnderAnMlpControllerOnTwoLevels) {
  const fs::path dir = scratch_dir("fmu-campaign");
  const std::string campaign = std::string(MFAL_SOURCE_DIR) + "/campaigns/fmu/plant.json";
  for (const char *out : {"a", "b"}) {
    const ProcessResult r = mfal({"run", campaign, "--out", (dir / out).string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const json run = read_json(dir / "a" / "summary.json").at("runs").at(0);
  EXPECT_GE(run.at("confirmed").get<int>(), 1) << run.dump();
  EXPECT_GT(run.at("cost_per_level").at(0).get<double>(), 0);  // both levels searched
  EXPECT_GT(run.at("cost_per_level").at(1).get<double>(), 0);
  // Every evaluation's robustness against the closed loop written out here:
  // the plant's exact step under the held input u = clamp(-2 x, -1, 1).
  const Csv a = read_csv(dir / "a" / "evaluations.csv"), b = read_csv(dir / "b" / "evaluations.csv");
  ASSERT_GT(a.rows.size(), 10u);
  // The input columns lie between the simulator and the robustness.
  const size_t x0 = a.column("simulator") + 1;
  ASSERT_EQ(a.column("robustness") - x0, 3u);
  int top_level = 0;
  for (size_t i = 0; i < a.rows.size(); ++i) {
    const auto &row = a.rows[i];
    const bool top = a.at(i, "level") == "1";
    top_level += top;
    const double rho =
        closed_loop_robustness(std::stod(row.at(x0)), std::stod(row.at(x0 + 1)), std::stod(row.at(x0 + 2)), top ? 0.05 : 0.25);
    EXPECT_NEAR(std::stod(a.at(i, "robustness")), rho, 1e-9) << "evaluation " << a.at(i, "index");
  }
  EXPECT_GE(top_level, 3);
  // The same campaign and seed give the same evaluations (times aside).
  ASSERT_EQ(a.header, b.header);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  const std::vector<size_t> times = {a.column("wall_time"), a.column("fit_time"), a.column("acq_time")};
  for (size_t i = 0; i < a.rows.size(); ++i)
    for (size_t c = 0; c < a.header.size(); ++c)
      if (std::find(times.begin(), times.end(), c) == times.end())
        EXPECT_EQ(a.rows[i].at(c), b.rows[i].at(c)) << "row " << i << " column " << a.header[c];
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mfal::test
