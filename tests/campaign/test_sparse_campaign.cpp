// Campaigns on the sparse GP (model.approximation "sparse", docs/sparse-model.md)
// through the command line on real plugins: far fewer inducing points than
// observations, so the model is a real approximation (its decisions differ
// from the exact GP's); every acquisition (failure search, EI, LCB, MES,
// entropy search) proposes on it through the host model API, with pending
// points and per-predicate models too; a run repeats bit for bit and a
// resumed run continues exactly; a bad value is refused naming the file and
// the pointer.
#include "config/json_file.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

namespace mfal::campaign {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using test::run_mfal;

json sparse_forrester(const std::string &acquisition, int iterations, const std::string &approximation = "sparse") {
  json doc = config::load_json_file(test::campaign_file("test/forrester.json"));
  doc["methods"] = json::array({{{"name", "mfbo"}, {"acquisition", acquisition}}});
  doc["model"] = {{"refit_every", 3}, {"approximation", approximation}, {"inducing_points", 5}, {"fit_points", 6}};
  doc["initial"] = {{"points", {6, 3}}};
  doc["budget"] = {{"iterations", iterations}};
  doc["seeds"] = json::array({4});
  return doc;
}

test::CommandResult run(const fs::path &dir, const json &campaign, const std::string &out, bool resume = false) {
  test::write_text(dir / "c.json", campaign.dump(2));
  std::vector<std::string> args{"run", (dir / "c.json").string(), "--out", (dir / out).string(), "-q"};
  if (resume) args.push_back("--resume");
  return run_mfal(args);
}

const fs::path kJournal = fs::path("runs") / "mf-bo" / "seed-4" / "journal.jsonl";

size_t search_evaluations(const fs::path &journal) {
  size_t n = 0;
  for (const auto &line : test::journal_without_times(journal)) n += line.value("phase", std::string()) == "search";
  return n;
}

TEST(SparseCampaign, RepeatsResumesExactlyAndDiffersFromTheExactGp) {
  const auto dir = test::scratch_dir("sparse-campaign-resume");
  auto r = run(dir, sparse_forrester("ei", 12), "fresh");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("proposal failed"), std::string::npos) << r.err;
  r = run(dir, sparse_forrester("ei", 12), "again");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  test::expect_same_runs(dir / "fresh", dir / "again");
  // Cut short, then resumed to the full budget: the same runs.
  r = run(dir, sparse_forrester("ei", 5), "grown");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run(dir, sparse_forrester("ei", 12), "grown", true);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  test::expect_same_runs(dir / "grown", dir / "fresh");
  // 5 inducing points for up to 21 observations: not the exact GP's decisions.
  r = run(dir, sparse_forrester("ei", 12, "exact"), "exact");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(test::journal_without_times(dir / "fresh" / kJournal), test::journal_without_times(dir / "exact" / kJournal));
  EXPECT_EQ(search_evaluations(dir / "fresh" / kJournal), 12u);
}

// The sparse model's refits start from the previous refit's optimum, and
// every tenth scheduled one from the full start set: a run cut after warm
// refits, or just past a full one, resumes to the uninterrupted run's
// decisions bit for bit, under both refit policies.
TEST(SparseCampaign, ResumesExactlyAcrossRefitsFromThePreviousOptimum) {
  const auto dir = test::scratch_dir("sparse-campaign-warm-refits");
  for (const std::string policy : {"always", "when-moved"}) {
    json doc = sparse_forrester("ei", 14);
    doc["model"]["refit"] = policy;
    doc["model"]["refit_every"] = 1;  // refits at every iteration: the full ones at 1 and 11
    auto r = run(dir, doc, policy + "-fresh");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (int cut : {7, 12}) {
      const std::string out = policy + "-cut-" + std::to_string(cut);
      doc["budget"]["iterations"] = cut;
      r = run(dir, doc, out);
      ASSERT_EQ(r.exit_code, 0) << r.err;
      doc["budget"]["iterations"] = 14;
      r = run(dir, doc, out, true);
      ASSERT_EQ(r.exit_code, 0) << r.err;
      test::expect_same_runs(dir / out, dir / (policy + "-fresh"));
    }
  }
}

TEST(SparseCampaign, EveryAcquisitionProposesOnTheSparseModel) {
  for (const std::string acquisition : {"failure-search", "ei", "lcb", "mes", "entropy-search"}) {
    const auto dir = test::scratch_dir("sparse-campaign-" + acquisition);
    const auto r = run(dir, sparse_forrester(acquisition, 4), "out");
    ASSERT_EQ(r.exit_code, 0) << acquisition << ": " << r.err;
    EXPECT_EQ(r.err.find("proposal failed"), std::string::npos) << acquisition << ": " << r.err;
    EXPECT_EQ(search_evaluations(dir / "out" / kJournal), 4u) << acquisition;
  }
}

// Pending points (q = 3, believed observations of a sparse model) and one
// sparse GP per predicate, combined by the formula's min/max tree.
TEST(SparseCampaign, BatchesAndPerPredicateModelsRunOnIt) {
  const auto dir = test::scratch_dir("sparse-campaign-batch");
  json doc = sparse_forrester("ei", 8);
  doc["methods"][0]["batch"] = 3;
  doc["model"]["type"] = "per-predicate";
  doc["system"]["specification"]["formula"] = "always (y >= 0 and y <= 10)";
  auto r = run(dir, doc, "a");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("proposal failed"), std::string::npos) << r.err;
  EXPECT_EQ(search_evaluations(dir / "a" / kJournal), 8u);
  r = run(dir, doc, "b");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  test::expect_same_runs(dir / "a", dir / "b");
}

TEST(SparseCampaign, ABadApproximationIsRefusedWithItsPointer) {
  const auto dir = test::scratch_dir("sparse-campaign-bad");
  json doc = sparse_forrester("ei", 2, "nearest");
  test::write_text(dir / "c.json", doc.dump(2));
  auto r = run_mfal({"validate", (dir / "c.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("c.json: /model/approximation"), std::string::npos) << r.err;
  doc = sparse_forrester("ei", 2);
  doc["model"]["inducing_points"] = 0;
  r = run(dir, doc, "out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("c.json: /model/inducing_points"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
}

}  // namespace
}  // namespace mfal::campaign
