// Results of a real (tiny) campaign: the files parse, agree with each other
// and with the journals; the two counterexample counts are what their
// definitions say; the report is well-formed XHTML with charts and names
// every method; a second run into the same folder is refused.
#include "report/report.hpp"
#include "campaign/results.hpp"
#include "campaign/runner.hpp"
#include "common/errors.hpp"
#include "config/json_file.hpp"
#include "helpers.hpp"
#include "../foundation/csv.hpp"

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <gtest/gtest.h>

#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace mfal::campaign {
namespace {

using nlohmann::json;

struct Results {
  std::filesystem::path dir;
  CampaignRecord record;
};

const Results &forrester() {
  static const Results r = [] {
    Results out;
    out.dir = test::scratch_dir("results") / "forrester";
    out.record = run_campaign(load_campaign(test::campaign_file("test/forrester.json")), test::registry(), out.dir,
                              RunOptions{false, 2, true});
    write_report(out.dir, out.dir / "report.html");
    return out;
  }();
  return r;
}

TEST(CampaignResults, FilesAgreeWithTheJournals) {
  const auto &r = forrester();
  ASSERT_EQ(r.record.runs.size(), 6u);  // 3 methods x 2 seeds
  const auto reloaded = load_results(r.dir);
  ASSERT_EQ(reloaded.runs.size(), r.record.runs.size());
  size_t total = 0;
  for (size_t i = 0; i < reloaded.runs.size(); ++i) {
    ASSERT_EQ(reloaded.runs[i].evaluations.size(), r.record.runs[i].evaluations.size());
    for (size_t k = 0; k < reloaded.runs[i].evaluations.size(); ++k)
      EXPECT_EQ(reloaded.runs[i].evaluations[k].result.robustness, r.record.runs[i].evaluations[k].result.robustness);
    total += reloaded.runs[i].evaluations.size();
  }
  const auto csv = mfal::test::read_csv(r.dir / "evaluations.csv");
  ASSERT_EQ(csv.rows.size(), total);
  ASSERT_TRUE(csv.has("robustness"));
  ASSERT_TRUE(csv.has("x"));

  const json summary = config::load_json_file(r.dir / "summary.json");
  const json cx = config::load_json_file(r.dir / "counterexamples.json").at("counterexamples");
  ASSERT_EQ(summary.at("runs").size(), 6u);
  for (const auto &run : summary.at("runs")) {
    const std::string label = run.at("label");
    const uint64_t seed = run.at("seed");
    // Recount from the CSV: the paper count is the negative non-confirmation rows.
    int paper = 0, rows = 0, top = 0;
    double cost = 0, min_top = 1e300;
    for (size_t i = 0; i < csv.rows.size(); ++i) {
      if (csv.at(i, "label") != label || std::stoull(csv.at(i, "seed")) != seed) continue;
      ++rows;
      const double rho = std::stod(csv.at(i, "robustness"));
      const bool confirm = csv.at(i, "phase") == "confirm";
      if (csv.at(i, "level") == "1") min_top = std::min(min_top, rho);
      if (confirm) continue;
      paper += rho < 0;
      top += csv.at(i, "level") == "1";
      cost += std::stod(csv.at(i, "cost"));
    }
    EXPECT_EQ(run.at("evaluations").get<int>(), rows);
    EXPECT_EQ(run.at("paper_count").get<int>(), paper) << label << " seed " << seed;
    EXPECT_EQ(run.at("top_level_evaluations").get<int>(), top);
    EXPECT_DOUBLE_EQ(run.at("cost").get<double>(), cost);
    EXPECT_DOUBLE_EQ(run.at("min_top_robustness").get<double>(), min_top);
    // counterexamples.json lists exactly the paper count for this run, and the
    // confirmed count is its distinct top-level entries.
    int listed = 0, distinct = 0;
    for (const auto &c : cx)
      if (c.at("label") == label && c.at("seed") == seed) {
        ++listed;
        distinct += c.at("distinct_top_level").get<bool>();
        EXPECT_LT(c.at("robustness").get<double>(), 0.0);
        const std::string status = c.at("status");
        if (c.at("level") == 1) EXPECT_EQ(status, "top-level");
        else EXPECT_TRUE(status == "confirmed" || status == "refuted" || status == "duplicate") << status;  // confirm: "end"
        if (status == "confirmed") EXPECT_LT(c.at("confirmation").at("robustness").get<double>(), 0.0);
        if (status == "duplicate") {
          // It shares the confirmation of the counterexample it duplicates.
          const size_t of = c.at("duplicate_of").at("evaluation");
          bool found = false;
          for (const auto &o : cx)
            if (o.at("label") == label && o.at("seed") == seed && o.at("evaluation") == of) {
              found = true;
              EXPECT_EQ(o.at("confirmation"), c.at("confirmation"));
              EXPECT_LE(o.at("robustness").get<double>(), c.at("robustness").get<double>());  // most negative first
            }
          EXPECT_TRUE(found) << "duplicate_of names no counterexample";
        }
      }
    EXPECT_EQ(listed, paper);
    EXPECT_EQ(run.at("confirmed").get<int>(), distinct);
    EXPECT_LE(distinct, paper + run.at("confirmation").at("evaluations").get<int>());
  }
  // Forrester has counterexamples (f < 0 on about half of [0, 1]): the runs find some.
  EXPECT_GT(cx.size(), 0u);
  // The worst trace replays the journal's robustness exactly.
  const json worst = config::load_json_file(r.dir / "worst_trace.json");
  EXPECT_EQ(worst.at("robustness").get<double>(), worst.at("replayed_robustness").get<double>());
}

// The summary's one line of real failures: per method, the mean over seeds of
// the distinct confirmed counterexamples (counted in counterexamples.json) and
// of the total cost (every row of evaluations.csv, confirmations included).
TEST(CampaignResults, SummaryNamesTheRealFailuresOfEveryMethodAndTheirCost) {
  const auto &r = forrester();
  const auto csv = mfal::test::read_csv(r.dir / "evaluations.csv");
  const json cx = config::load_json_file(r.dir / "counterexamples.json").at("counterexamples");
  std::vector<std::string> labels;
  std::map<std::string, double> confirmed, cost, seeds;
  for (const auto &run : r.record.runs) {
    if (!seeds.count(run.label)) labels.push_back(run.label);
    seeds[run.label] += 1;
  }
  for (size_t i = 0; i < csv.rows.size(); ++i) cost[csv.at(i, "label")] += std::stod(csv.at(i, "cost"));
  for (const auto &c : cx) confirmed[c.at("label").get<std::string>()] += c.at("distinct_top_level").get<bool>();
  std::ostringstream expected;
  expected << std::fixed << std::setprecision(1) << "  real failures on " << r.record.system.simulators.back() << ":";
  for (size_t k = 0; k < labels.size(); ++k)
    expected << (k ? ", " : " ") << labels[k] << " " << confirmed[labels[k]] / seeds[labels[k]] << " for total cost "
             << cost[labels[k]] / seeds[labels[k]];
  expected << "\n";
  const std::string text = summary_text(r.record, campaign_summary(r.record), r.dir);
  EXPECT_NE(text.find(expected.str()), std::string::npos) << "expected\n" << expected.str() << "in\n" << text;
  EXPECT_GT(labels.size(), 1u);
}

// The tests' reader of evaluations.csv reads back what results.cpp quotes: a
// label with a comma, a doubled quote, a line break, an empty last field.
TEST(CampaignResults, CsvReaderReadsQuotedFields) {
  const auto file = test::scratch_dir("results-csv") / "quoted.csv";
  std::ofstream(file) << "label,x,failure\n\"a, \"\"b\"\"\",1,\n\"two\nlines\",2,\"plugin: \"\"x\"\"\"\n";
  const auto csv = mfal::test::read_csv(file);
  ASSERT_EQ(csv.rows.size(), 2u);
  EXPECT_EQ(csv.rows[0], (std::vector<std::string>{"a, \"b\"", "1", ""}));
  EXPECT_EQ(csv.rows[1], (std::vector<std::string>{"two\nlines", "2", "plugin: \"x\""}));
}

TEST(CampaignResults, RerunIntoTheSameFolderIsRefused) {
  const auto &r = forrester();
  EXPECT_THROW(run_campaign(r.record.campaign, test::registry(), r.dir, RunOptions{false, 1, true}), InputError);
}

TEST(CampaignReport, IsWellFormedAndNamesEveryMethod) {
  const auto &r = forrester();
  const std::string html = test::read_text(r.dir / "report.html");
  std::istringstream in(html.substr(html.find("<html")));
  boost::property_tree::ptree tree;
  ASSERT_NO_THROW(boost::property_tree::read_xml(in, tree)) << "report.html is not well-formed XML";
  size_t svgs = 0;
  for (size_t pos = html.find("<svg "); pos != std::string::npos; pos = html.find("<svg ", pos + 1)) ++svgs;
  EXPECT_GE(svgs, 5u);  // three progress charts, one level strip, one signal
  for (const char *label : {"MF-BO", "BO", "random"})
    EXPECT_NE(html.find(std::string(">") + label + "<"), std::string::npos) << label;
  // One inline script (sorting and collapsing the table), nothing loaded.
  const size_t script = html.find("<script>");
  ASSERT_NE(script, std::string::npos);
  EXPECT_EQ(html.find("<script", script + 1), std::string::npos);
  EXPECT_EQ(html.find("href=\"http"), std::string::npos) << "no external resources";
  EXPECT_EQ(html.find("src="), std::string::npos) << "no external resources";
}

}  // namespace
}  // namespace mfal::campaign
