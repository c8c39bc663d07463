// Hostile files against mfal: a manifest id far too long for the schema's
// pattern, sizes declared or given far beyond what the file holds, a
// campaign name that is a path, planted links at an output's temporary, at
// the training log and inside the results folder, a journal line changed in
// place, keys written twice, method labels that name one folder, a campaign
// that brings its own plugins to `validate`, a negative seed and a
// temporary left by a killed run.
#include "hostile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>

#include <unistd.h>

namespace mfal::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

ProcessResult mfal(const std::vector<std::string> &args, const std::map<std::string, std::optional<std::string>> &env = {}) {
  std::vector<std::string> argv{MFAL_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_process(argv, env);
}

std::string forrester_campaign(const fs::path &dir, const json &patch = json::object(), const std::string &name = "c.json") {
  json doc{{"system", {{"levels", {"forrester-high"}}, {"specification", {{"formula", "always (y >= 0)"}}}}},
           {"method", {{"name", "random"}}},
           {"initial", {{"points", {2}}}},
           {"budget", {{"iterations", 1}}}};
  doc.merge_patch(patch);
  return write_file(dir, name, doc.dump(2));
}

std::string slurp(const fs::path &file) {
  std::stringstream s;
  s << std::ifstream(file).rdbuf();
  return s.str();
}

TEST(HostileFiles, AManifestIdOfThirtyThousandCharactersIsAProblemNotACrash) {
  const auto dir = scratch_dir("hostile-long-id");
  write_file(dir, "long.plugin.json",
             json{{"id", std::string(30000, 'a')},
                  {"kind", "simulator"},
                  {"library", "libnone.so"},
                  {"abi", {{"major", 1}, {"minor", 0}}},
                  {"description", "an id of 30,000 characters"}}
                 .dump());
  const auto r = mfal({"plugins", "list"}, {{"MFAL_PLUGIN_PATH", dir.string()}});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE((r.out + r.err).find("/id: must have at most 64 characters"), std::string::npos) << r.err;
  // A pattern alone (no maxLength) is not matched against such a string either.
  EXPECT_EQ(mfal({"validate", forrester_campaign(dir)}, {{"MFAL_PLUGIN_PATH", dir.string()}}).exit_code, 0);
}

TEST(HostileFiles, DeclaredAndGivenSizesAreCheckedBeforeMemoryIsTaken) {
  const auto dir = scratch_dir("hostile-sizes");
  // A 300-byte policy declaring 100 million observations.
  const json policy{{"format", "mfal-policy"},
                    {"version", 1},
                    {"observation", {{"dim", 100000000}}},
                    {"layers", {{{"weights", {{"shape", {1, 4}}, {"data", {0, 0, 0, 0}}}}, {"bias", {0}}, {"activation", "linear"}}}},
                    {"head", {{"type", "discrete"}}}};
  const std::string policy_file = write_file(dir, "big.policy.json", policy.dump());
  const auto p = mfal({"policy", "eval", "--simulator", "cartpole", "--controller", "mlp", "--controller-config",
                       json{{"policy", policy_file}}.dump(), "--episodes", "1"});
  EXPECT_EQ(p.exit_code, 2) << p.err;
  EXPECT_NE(p.err.find("/observation/dim"), std::string::npos) << p.err;
  EXPECT_LT(p.peak_rss, 200L << 20) << "100 million doubles were allocated";

  // A trace over the input limit: refused before it is read.
  const fs::path trace = dir / "big.json";
  {
    std::ofstream out(trace);
    out << R"({"signals": ["x"], "signal_values": [)";
    const std::string row = "[0.125],";
    for (size_t n = 0; n * row.size() < (size_t{65} << 20); ++n) out << row;
    out << "[0]]}";
  }
  const auto t = mfal({"spec", "eval", "--formula", "always (x > 0)", "--trace", trace.string()});
  EXPECT_EQ(t.exit_code, 2) << t.err;
  EXPECT_NE(t.err.find(trace.string() + ": "), std::string::npos) << t.err;
  EXPECT_NE(t.err.find("more than the 64 MiB an input file may have"), std::string::npos) << t.err;
  EXPECT_LT(t.peak_rss, 200L << 20) << "the oversized trace was read";

  // A formula of 1.1 MB (a valid one, repeated) in a campaign.
  std::string formula = "always (y >= 0)";
  while (formula.size() < 1100000) formula += " and always (y >= 0)";
  const auto f = mfal({"validate", forrester_campaign(dir, {{"system", {{"specification", {{"formula", formula}}}}}})});
  EXPECT_EQ(f.exit_code, 2) << f.err.substr(0, 400);
  EXPECT_NE(f.err.find("more than the 1048576 a formula may have"), std::string::npos) << f.err.substr(0, 400);
  EXPECT_LT(f.peak_rss, 200L << 20) << "the formula was parsed";
}

TEST(HostileFiles, ACampaignNameIsALabelNotAPath) {
  const auto dir = scratch_dir("hostile-name");
  for (const char *name : {"../../x", "..", ".", "a/b", "tab\there"}) {
    const auto r = mfal({"validate", forrester_campaign(dir, {{"name", name}})});
    EXPECT_EQ(r.exit_code, 2) << name << r.err;
    EXPECT_NE(r.err.find("c.json: /name: campaign name "), std::string::npos) << r.err;
  }
  // A suite run with "..": nothing written above the results folder.
  const auto suite = dir / "suite";
  fs::create_directories(suite);
  forrester_campaign(suite, {{"name", ".."}}, "dots.json");
  const auto r = mfal({"run", suite.string(), "--out", (dir / "out" / "inner").string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "campaign.json"));
  EXPECT_EQ(mfal({"validate", forrester_campaign(dir, {{"name", "my campaign (v2)"}})}).exit_code, 0);
}

TEST(HostileFiles, SimulateOutWritesThroughNoPlantedLink) {
  const auto dir = scratch_dir("hostile-simulate-out");
  const fs::path victim = dir / "victim.txt", out = dir / "trace.json";
  write_file(dir, "victim.txt", "precious\n");
  fs::create_symlink(victim, dir / "trace.json.tmp");
  const auto r = mfal({"simulate", "--simulator", "forrester-high", "--param", "x=0.5", "--actions",
                       write_file(dir, "actions.json", "[]"), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(victim), "precious\n");
  EXPECT_FALSE(fs::is_symlink(out));
  EXPECT_NO_THROW(json::parse(slurp(out)));
}

TEST(HostileFiles, TheTrainingLogIsNeverWrittenThroughALink) {
  const auto dir = scratch_dir("hostile-train-log");
  const fs::path victim = dir / "victim.txt", log = dir / "log.csv";
  write_file(dir, "victim.txt", "precious\n");
  fs::create_symlink(victim, log);
  const auto r = mfal({"train", "--simulator", "cartpole", "--seed", "1", "--out", (dir / "policy.json").string(),
                       "--log", log.string(), "--hyper", R"({"total_steps":1024,"rollout_steps":512})",
                       "--validation-episodes", "1", "--final-episodes", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(victim), "precious\n");
  ASSERT_FALSE(fs::is_symlink(log));
  // The header and one line per iteration (1024 steps in rollouts of 512: two).
  const std::string text = slurp(log);
  EXPECT_EQ(text.rfind("iteration,env_steps,", 0), 0u) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3) << text;
}

// The lines of a file, without their newlines; and back.
std::vector<std::string> lines_of(const fs::path &file) {
  std::vector<std::string> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}
void write_lines(const fs::path &file, const std::vector<std::string> &lines) {
  std::ofstream out(file, std::ios::trunc);
  for (const auto &l : lines) out << l << "\n";
}

// Evaluation lines as JSON without what differs between identical runs
// (the times, and so the checksum).
std::vector<json> evaluations_without_times(const fs::path &journal) {
  std::vector<json> out;
  for (const auto &line : lines_of(journal)) {
    json j = json::parse(line);
    if (j.at("type") != "evaluation") continue;
    for (const char *k : {"wall_time", "fit_time", "acq_time", "crc"}) j.erase(k);
    out.push_back(j);
  }
  return out;
}

TEST(HostileFiles, AJournalLineChangedInPlaceIsRefusedOnResume) {
  const auto dir = scratch_dir("hostile-journal-edit");
  const auto out = dir / "out";
  ASSERT_EQ(mfal({"run", forrester_campaign(dir), "--out", out.string(), "--quiet"}).exit_code, 0);
  const fs::path journal = out / "runs" / "random" / "seed-0" / "journal.jsonl";
  const auto lines = lines_of(journal);
  ASSERT_EQ(lines.size(), 4u);  // the header, two initial points, one iteration
  // A digit of the first evaluation's robustness flipped: still JSON, still a number.
  auto edited = lines;
  const size_t digit = edited[1].find("\"robustness\":") + 16;
  ASSERT_TRUE(std::isdigit(static_cast<unsigned char>(edited[1][digit]))) << edited[1];
  edited[1][digit] = edited[1][digit] == '3' ? '4' : '3';
  write_lines(journal, edited);
  const auto r = mfal({"run", forrester_campaign(dir), "--out", out.string(), "--resume", "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(journal.string() + ":2: corrupt journal line: its checksum does not match"), std::string::npos)
      << r.err;
  EXPECT_EQ(lines_of(journal), edited);  // refused, nothing rewritten
}

TEST(HostileFiles, AJournalWrittenBeforeChecksumsResumesUnderALargerBudget) {
  const auto dir = scratch_dir("hostile-journal-v1");
  ASSERT_EQ(mfal({"run", forrester_campaign(dir), "--out", (dir / "old").string(), "--quiet"}).exit_code, 0);
  const fs::path journal = dir / "old" / "runs" / "random" / "seed-0" / "journal.jsonl";
  // The journal as it was written before lines had checksums (format 1).
  std::vector<std::string> old;
  for (const auto &line : lines_of(journal)) {
    json j = json::parse(line);
    j.erase("crc");
    j.erase("journal_format");
    old.push_back(j.dump());
  }
  write_lines(journal, old);
  const std::string larger = forrester_campaign(dir, {{"budget", {{"iterations", 3}}}}, "larger.json");
  const auto r = mfal({"run", larger, "--out", (dir / "old").string(), "--resume", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(mfal({"run", larger, "--out", (dir / "fresh").string(), "--quiet"}).exit_code, 0);
  EXPECT_EQ(evaluations_without_times(journal),
            evaluations_without_times(dir / "fresh" / "runs" / "random" / "seed-0" / "journal.jsonl"));
  // Rewritten for the larger budget, it is a checksummed journal now: every line ends in its checksum.
  for (const auto &line : lines_of(journal)) EXPECT_NE(line.find(",\"crc\":\""), std::string::npos) << line;
  EXPECT_EQ(json::parse(lines_of(journal).front()).at("journal_format"), 2);
}

TEST(HostileFiles, LinksInsideTheResultsFolderAreRefused) {
  const auto dir = scratch_dir("hostile-links");
  const std::string campaign = forrester_campaign(dir);
  // A hard link at .lock to a file of the user's.
  write_file(dir, "precious.txt", "precious\n");
  fs::create_directories(dir / "out1");
  fs::create_hard_link(dir / "precious.txt", dir / "out1" / ".lock");
  const auto hard = mfal({"run", campaign, "--out", (dir / "out1").string(), "--quiet"});
  EXPECT_EQ(hard.exit_code, 2) << hard.err;
  EXPECT_NE(hard.err.find("hard links"), std::string::npos) << hard.err;
  EXPECT_EQ(slurp(dir / "precious.txt"), "precious\n");
  // runs/ pointing elsewhere.
  fs::create_directories(dir / "elsewhere");
  fs::create_directories(dir / "out2");
  fs::create_directory_symlink(dir / "elsewhere", dir / "out2" / "runs");
  const auto soft = mfal({"run", campaign, "--out", (dir / "out2").string(), "--quiet"});
  EXPECT_EQ(soft.exit_code, 2) << soft.err;
  EXPECT_NE(soft.err.find("runs: is a symbolic link"), std::string::npos) << soft.err;
  EXPECT_TRUE(fs::is_empty(dir / "elsewhere"));
}

TEST(HostileFiles, AKeyWrittenTwiceIsRefusedWithFileLineAndKey) {
  const auto dir = scratch_dir("hostile-duplicates");
  const std::string campaign = write_file(dir, "c.json", R"J({
  "system": {"levels": ["forrester-high"], "specification": {"formula": "always (y >= 0)"}},
  "method": {"name": "random"},
  "budget": {"iterations": 2,
             "iterations": 1000000}
})J");
  const auto r = mfal({"validate", campaign});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(campaign + ":5:14: the key \"iterations\" is written twice in this object"), std::string::npos)
      << r.err;
  // The same key in two objects is fine.
  EXPECT_EQ(mfal({"validate", forrester_campaign(dir, {{"space", {{"params", {{"x", {{"lower", 0.1}}}}}}}})}).exit_code, 0);
  // A manifest with two libraries is a problem of that manifest.
  const auto plugins = dir / "plugins";
  fs::create_directories(plugins);
  write_file(plugins, "two.plugin.json",
             R"({"id": "two", "kind": "simulator", "library": "a.so", "library": "b.so", "abi": {"major": 1, "minor": 0}, "description": "two libraries"})");
  const auto list = mfal({"plugins", "list"}, {{"MFAL_PLUGIN_PATH", plugins.string()}});
  EXPECT_NE((list.out + list.err).find("two.plugin.json:1:55: the key \"library\" is written twice"), std::string::npos)
      << list.out << list.err;
}

TEST(HostileFiles, MethodLabelsThatNameOneFolderAreCaughtByValidate) {
  const auto dir = scratch_dir("hostile-labels");
  const auto file = forrester_campaign(
      dir, {{"method", nullptr},
            {"methods", {{{"name", "random"}, {"label", "MF BO"}}, {{"name", "random"}, {"label", "mf-bo"}}}}});
  const auto r = mfal({"validate", file});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("/methods/1/label: label 'mf-bo' and label 'MF BO' both name the results folder runs/mf-bo"),
            std::string::npos)
      << r.err;
}

TEST(HostileFiles, ValidateOpensNoLibraryOfTheCampaignsOwnPluginsUnlessAskedTo) {
  const auto dir = scratch_dir("hostile-validate-code");
  fs::create_directories(dir / "plugins");
  // The campaign's own plugin: its create() segfaults (a stand-in for any code in it).
  write_file(dir / "plugins", "own.plugin.json",
             json{{"id", "own-simulator"},
                  {"kind", "simulator"},
                  {"plugin", "fx-hostile"},
                  {"library", (fs::path(MFAL_HOSTILE_FIXTURE_DIR) / "fx_hostile" / "libmfal_fx_hostile.so").string()},
                  {"abi", {{"major", 1}, {"minor", 0}}},
                  {"description", "the campaign's own simulator"},
                  {"fidelity", 0},
                  {"cost", 1},
                  {"config", {{"fault", "crash-create"}}}}
                 .dump());
  const std::string file = write_file(dir, "c.json",
                                      json{{"system", {{"levels", {"own-simulator"}}, {"specification", {{"formula", "always (y > 0)"}}}}},
                                           {"method", {{"name", "random"}}},
                                           {"plugins", {"plugins"}}}
                                          .dump());
  const auto plain = mfal({"validate", file});
  EXPECT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_NE(plain.out.find("the campaign's own plugins (own-simulator) were not loaded: pass --load"), std::string::npos)
      << plain.out;
  const auto loaded = mfal({"validate", file, "--load"});
  EXPECT_EQ(loaded.exit_code, 1) << loaded.err;
  EXPECT_NE(loaded.err.find("crashed while it was being created"), std::string::npos) << loaded.err;
  // An id that does not resolve is still an error without --load.
  const std::string typo = write_file(dir, "typo.json",
                                      json{{"system", {{"levels", {"own-simulatr"}}, {"specification", {{"formula", "always (y > 0)"}}}}},
                                           {"method", {{"name", "random"}}},
                                           {"plugins", {"plugins"}}}
                                          .dump());
  EXPECT_EQ(mfal({"validate", typo}).exit_code, 2);
}

TEST(HostileFiles, ANullInAJsonTraceNamesTheFile) {
  const auto dir = scratch_dir("hostile-null-trace");
  const std::string trace = write_file(dir, "t.json", R"({"signals": ["x", "y"], "signal_values": [[1, null], [2, 3]]})");
  const auto r = mfal({"spec", "eval", "--formula", "always y > 0", "--trace", trace});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("mfal: " + trace + ": "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("signal 'y' is NaN at row 0"), std::string::npos) << r.err;
}

TEST(HostileFiles, ANegativeSeedIsBadInput) {
  for (const std::vector<std::string> &args :
       {std::vector<std::string>{"simulate", "--simulator", "forrester-high", "--seed", "-1"},
        std::vector<std::string>{"policy", "eval", "--simulator", "cartpole", "--controller", "policy-cartpole",
                                 "--first-seed", "-1"}}) {
    const auto r = mfal(args);
    EXPECT_EQ(r.exit_code, 2) << args[0] << r.err;
    EXPECT_NE(r.err.find("a seed is a whole number from 0"), std::string::npos) << r.err;
  }
}

TEST(HostileFiles, ATemporaryLeftByAKilledRunIsRemovedOnResume) {
  const auto dir = scratch_dir("hostile-stray");
  const std::string campaign = forrester_campaign(dir);
  const auto out = dir / "out";
  ASSERT_EQ(mfal({"run", campaign, "--out", out.string(), "--quiet"}).exit_code, 0);
  write_file(out, ".campaign.json.Ab12Cd", "{\"half\":");
  write_file(out, ".notes.Ab12Cd", "the user's");  // not a temporary of a results file
  const auto r = mfal({"run", campaign, "--out", out.string(), "--resume", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / ".campaign.json.Ab12Cd"));
  EXPECT_TRUE(fs::exists(out / ".notes.Ab12Cd"));
}

}  // namespace
}  // namespace mfal::test
