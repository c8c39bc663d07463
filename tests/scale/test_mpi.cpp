// `mpirun -n K mfal run CAMPAIGN` (rank 0 drives, K-1 ranks evaluate) gives
// the single-process results for the same campaign and batch, with one and
// with two evaluator ranks, for a campaign of two methods.
#include "config/json_file.hpp"
#include "process.hpp"
#include "../campaign/helpers.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>

namespace mfal::campaign {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::map<size_t, json> evaluations_of(const fs::path &journal) {
  std::map<size_t, json> out;
  std::ifstream in(journal);
  for (std::string line; std::getline(in, line);) {
    json j = json::parse(line);
    if (j.at("type") != "evaluation") continue;
    for (const char *k : {"wall_time", "fit_time", "acq_time"}) j.erase(k);
    if (j.value("status", "ok") == "ok") j.erase("status");  // journals before statuses had none
    EXPECT_TRUE(out.emplace(j.at("index").get<size_t>(), j).second) << journal;
  }
  return out;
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
    const auto r = mfal::test::run_process({MFAL_MPIRUN, "-n", ranks, "--oversubscribe", "--allow-run-as-root", MFAL_BINARY,
                                      "run", file.string(), "--out", out.string(), "-q"});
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

}  // namespace
}  // namespace mfal::campaign
