// The report of a real campaign read back: it leads with the answer (the
// real failures, then where they are, the counterexample table last), and
// its tables of predicates, lower-level judgements and counterexamples
// agree with counterexamples.json and evaluations.csv, counted here
// independently of the report's code; the replayed episodes behind the
// rows' "signals" buttons are the first distinct confirmed ones.
#include "../campaign/helpers.hpp"
#include "../foundation/csv.hpp"
#include "page_fixture.hpp"
#include "campaign/counterexample_traces.hpp"
#include "config/json_file.hpp"

#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <tuple>

namespace mfal::campaign {
namespace {

using nlohmann::json;
using test::report_page;

size_t position(const std::string &html, const std::string &needle) {
  const size_t at = html.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return at;
}

TEST(ReportPage, LeadsWithTheFailuresThenWhereTheyAreAndEndsWithTheTable) {
  const std::string &html = report_page().html;
  const size_t found = position(html, "<div class=\"failures-found\">");
  const size_t where = position(html, "<div class=\"where\">");
  const size_t progress = position(html, "Progress over total cost");
  const size_t worst = position(html, "The worst counterexample");
  const size_t table = position(html, "<table class=\"sortable counterexamples\"");
  EXPECT_LT(found, where);
  EXPECT_LT(where, progress);
  EXPECT_LT(progress, worst);
  EXPECT_LT(worst, table);
  EXPECT_EQ(html.find("<table", table + 1), std::string::npos) << "the counterexample table comes last";
  EXPECT_EQ(html.find("src="), std::string::npos) << "no external resources";
  EXPECT_EQ(html.find("href=\"http"), std::string::npos) << "no external resources";
}

// (label, seed, index) -> predicate values, from evaluations.csv.
std::map<std::tuple<std::string, uint64_t, size_t>, std::vector<double>> csv_predicates(const std::filesystem::path &f) {
  const mfal::test::Csv csv = mfal::test::read_csv(f);
  std::map<std::tuple<std::string, uint64_t, size_t>, std::vector<double>> out;
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    std::vector<double> p;
    for (size_t k = 0; csv.has("predicate_" + std::to_string(k)); ++k)
      p.push_back(std::stod(csv.at(i, "predicate_" + std::to_string(k))));
    out[{csv.at(i, "label"), std::stoull(csv.at(i, "seed")), std::stoul(csv.at(i, "index"))}] = p;
  }
  return out;
}

TEST(ReportPage, PredicateTableCountsTheViolatedPredicatesOfEveryConfirmedCounterexample) {
  const auto &page = report_page();
  const auto predicates = csv_predicates(page.dir / "evaluations.csv");
  std::vector<size_t> violated(2, 0);
  size_t judged = 0;
  for (const auto &c : page.counterexamples.at("counterexamples")) {
    if (!c.at("distinct_top_level").get<bool>()) continue;
    const size_t at = c.contains("confirmation") ? c.at("confirmation").at("evaluation").get<size_t>()
                                                 : c.at("evaluation").get<size_t>();
    const auto &p = predicates.at({c.at("label"), c.at("seed"), at});
    ASSERT_EQ(p.size(), 2u);
    ++judged;
    for (size_t k = 0; k < 2; ++k) violated[k] += p[k] < 0;
  }
  ASSERT_GT(judged, 0u);
  ASSERT_GT(violated[0] + violated[1], 0u);
  for (size_t k = 0; k < 2; ++k) {
    const std::regex row("<td class=\"l\">P" + std::to_string(k + 1) + "</td><td class=\"l\"><code>[^<]*</code></td><td>([0-9]+) of ([0-9]+)</td>");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(page.html, m, row)) << "P" << k + 1;
    EXPECT_EQ(std::stoul(m[1].str()), violated[k]) << "P" << k + 1;
    EXPECT_EQ(std::stoul(m[2].str()), judged);
  }
}

TEST(ReportPage, LowerLevelJudgementMatchesTheCounterexamplesStatuses) {
  const auto &page = report_page();
  std::map<std::string, size_t> status;
  size_t found = 0;
  for (const auto &c : page.counterexamples.at("counterexamples"))
    if (c.at("label") == "MF-BO" && c.at("level") == 0) {
      ++found;
      ++status[c.at("status").get<std::string>()];
    }
  ASSERT_GT(found, 0u);
  const std::regex row(">MF-BO</td><td class=\"l\">0: <code>currin-low</code></td><td>([0-9]+)</td><td>([0-9]+)</td>"
                       "<td>([0-9]+)</td><td>([^<]*)</td><td>([0-9]+)</td><td>([0-9]+)</td>");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(page.html, m, row));
  EXPECT_EQ(std::stoul(m[1].str()), found);
  EXPECT_EQ(std::stoul(m[2].str()), status["confirmed"]);
  EXPECT_EQ(std::stoul(m[3].str()), status["refuted"]);
  EXPECT_EQ(std::stoul(m[5].str()), status["duplicate"]);
  EXPECT_EQ(std::stoul(m[6].str()), status["unconfirmed"]);
  const size_t judged = status["confirmed"] + status["refuted"];
  if (judged) {
    const long rate = std::lround(100.0 * static_cast<double>(status["confirmed"]) / static_cast<double>(judged));
    EXPECT_EQ(m[4].str().substr(0, m[4].str().find(" %")), std::to_string(rate));
  }
}

TEST(ReportPage, TableHoldsEveryDistinctConfirmedCounterexample) {
  const auto &page = report_page();
  size_t distinct = 0;
  for (const auto &c : page.counterexamples.at("counterexamples")) distinct += c.at("distinct_top_level").get<bool>();
  const size_t table = page.html.find("<table class=\"sortable counterexamples\"");
  ASSERT_NE(table, std::string::npos);
  const size_t body = page.html.find("<tbody>", table), end = page.html.find("</tbody>", table);
  size_t rows = 0;
  for (size_t at = page.html.find("<tr>", body); at < end; at = page.html.find("<tr>", at + 1)) ++rows;
  EXPECT_EQ(rows, distinct);
  EXPECT_GT(rows, 20u) << "the campaign must give more rows than the table shows at first";
}

TEST(ReportPage, EveryTracedCounterexampleIsADistinctConfirmedOneReplayedExactly) {
  const auto &page = report_page();
  const json traces = config::load_json_file(page.dir / "counterexample_traces.json");
  std::vector<size_t> distinct;
  for (const auto &c : page.counterexamples.at("counterexamples"))
    if (c.at("distinct_top_level").get<bool>()) distinct.push_back(c.at("id"));
  ASSERT_EQ(traces.size(), std::min(distinct.size(), kTracedCounterexamples));
  for (size_t k = 0; k < traces.size(); ++k) {
    const json &t = traces[k];
    EXPECT_EQ(t.at("counterexample").get<size_t>(), distinct[k]);  // the first ones, in order
    EXPECT_EQ(t.at("robustness").get<double>(), t.at("replayed_robustness").get<double>());
    EXPECT_LT(t.at("robustness").get<double>(), 0.0);
    EXPECT_EQ(t.at("level").get<uint32_t>(), 1u);
    const std::string button = "data-trace=\"e0-c0-" + std::to_string(distinct[k]) + "\"";
    EXPECT_NE(page.html.find(button), std::string::npos) << button;
    EXPECT_NE(page.html.find("<template id=\"e0-c0-" + std::to_string(distinct[k]) + "\">"), std::string::npos);
  }
}

}  // namespace
}  // namespace mfal::campaign
