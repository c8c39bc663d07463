// The report of a real suite that searches input signals (ARCH-COMP CC1 on
// the arch plugins in two campaigns of one requirement, and a requirement
// nothing violates): it leads with one entry per requirement, whose table
// rows (falsification rate, mean and median top-level simulations and
// total cost to the first violation) and chosen best falsifying input (the
// lowest top-level robustness over every campaign, method and seed) agree
// with evaluations.csv counted here independently of the report's code; the
// requirement without a violation says so and draws nothing. A campaign
// without input signals gets no such section.
#include "../campaign/helpers.hpp"
#include "../foundation/csv.hpp"
#include "page_fixture.hpp"
#include "config/json_file.hpp"
#include "report/report.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <regex>

namespace mfal::campaign {
namespace {

using nlohmann::json;
using test::requirements_page;

const std::filesystem::path kData = MFAL_SOURCE_DIR "/tests/report/data/requirements";

struct Row {
  std::string label;
  uint64_t seed = 0;
  size_t index = 0;
  uint32_t level = 0;
  double robustness = 0, cost = 0;
  bool ok = false;
};

std::vector<Row> evaluation_rows(const std::filesystem::path &file) {
  const mfal::test::Csv csv = mfal::test::read_csv(file);
  std::vector<Row> rows;
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    Row r;
    r.label = csv.at(i, "label");
    r.seed = std::stoull(csv.at(i, "seed"));
    r.index = std::stoul(csv.at(i, "index"));
    r.level = static_cast<uint32_t>(std::stoul(csv.at(i, "level")));
    r.ok = csv.at(i, "status") == "ok";
    r.robustness = r.ok ? std::stod(csv.at(i, "robustness")) : 0.0;
    r.cost = std::stod(csv.at(i, "cost"));
    rows.push_back(r);
  }
  return rows;
}

struct Campaign {
  std::string name, requirement;
  uint32_t top = 0;
  bool multi_fidelity_methods = false;  // has an mfbo method
  std::vector<Row> rows;
};

// The suite's campaigns as their files declare them, with their results.
std::vector<Campaign> campaigns() {
  std::vector<Campaign> out;
  for (const char *file : {"cc-apart.json", "cc1-models.json", "cc1-random.json"}) {
    const json doc = config::load_json_file(kData / file);
    Campaign c{doc.at("name"), doc.at("experiment"), static_cast<uint32_t>(doc.at("system").at("levels").size() - 1),
               false, {}};
    for (const auto &m : doc.at("methods")) c.multi_fidelity_methods = c.multi_fidelity_methods || m.at("name") == "mfbo";
    c.rows = evaluation_rows(requirements_page().dir / c.name / "evaluations.csv");
    EXPECT_FALSE(c.rows.empty()) << c.name;
    out.push_back(std::move(c));
  }
  return out;
}

std::string one_decimal(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// (requirement, method) -> the table's cells FR, mean sims, median sims, mean cost, median cost.
using Cells = std::vector<std::string>;
std::map<std::pair<std::string, std::string>, Cells> expected_table() {
  std::map<std::pair<std::string, std::string>, Cells> out;
  auto mean = [](const std::vector<double> &v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
  };
  for (const auto &c : campaigns()) {
    std::map<std::string, std::map<uint64_t, std::vector<Row>>> runs;
    for (const auto &r : c.rows) runs[r.label][r.seed].push_back(r);
    for (auto &[label, seeds] : runs) {
      std::vector<double> sims, costs;
      for (auto &[seed, rows] : seeds) {
        std::sort(rows.begin(), rows.end(), [](const Row &a, const Row &b) { return a.index < b.index; });
        double cost = 0;
        size_t n = 0;
        for (const auto &r : rows) {
          cost += r.cost;
          if (r.level != c.top) continue;
          ++n;
          if (r.ok && r.robustness < 0) {
            sims.push_back(static_cast<double>(n));
            costs.push_back(cost / r.cost);  // in top-level simulations
            break;
          }
        }
      }
      const bool cost_columns = c.multi_fidelity_methods && label == "MF-BO";
      const std::string none = "&#8211;";
      out[{c.requirement, label}] = {
          std::to_string(sims.size()) + "/" + std::to_string(seeds.size()),
          sims.empty() ? none : one_decimal(mean(sims)),
          sims.empty() ? none : one_decimal(median(sims)),
          cost_columns ? (sims.empty() ? none : one_decimal(mean(costs))) : "",
          cost_columns ? (sims.empty() ? none : one_decimal(median(costs))) : ""};
    }
  }
  return out;
}

// The requirements section, and its entry for `requirement`.
std::string section() {
  const std::string &html = requirements_page().html;
  const size_t from = html.find("<section class=\"requirements\">");
  EXPECT_NE(from, std::string::npos);
  return html.substr(from, html.find("</section>", from) - from);
}
std::string entry(const std::string &requirement) {
  const std::string s = section();
  const size_t from = s.find("<div class=\"requirement\" data-requirement=\"" + requirement + "\"");
  EXPECT_NE(from, std::string::npos) << requirement;
  if (from == std::string::npos) return "";
  const size_t to = s.find("<div class=\"requirement\" ", from + 1);
  return s.substr(from, to == std::string::npos ? std::string::npos : to - from);
}

TEST(ReportRequirements, LeadsWithOneEntryPerRequirementBeforeTheExperiments) {
  const std::string &html = requirements_page().html;
  const size_t summary = html.find("<section class=\"requirements\">");
  ASSERT_NE(summary, std::string::npos);
  EXPECT_LT(summary, html.find("<section id=\"experiment-0\">"));
  EXPECT_EQ(html.find("<section class=\"requirements\">", summary + 1), std::string::npos);
  // One entry per requirement, in the report's order, each linking to its section.
  const std::string s = section();
  const size_t apart = s.find("data-requirement=\"CC apart\" data-violated"),
               cc1 = s.find("data-requirement=\"CC1\" data-violated");
  ASSERT_NE(apart, std::string::npos);
  ASSERT_NE(cc1, std::string::npos);
  EXPECT_LT(apart, cc1);
  EXPECT_NE(entry("CC apart").find("<a href=\"#experiment-0\">CC apart</a>"), std::string::npos);
  EXPECT_NE(entry("CC1").find("<a href=\"#experiment-1\">CC1</a>"), std::string::npos);
  EXPECT_NE(html.find("<section id=\"experiment-1\">\n<h2>CC1</h2>"), std::string::npos);
}

TEST(ReportRequirements, TheTableCountsAsTheCompetitionDoes) {
  const auto expected = expected_table();
  ASSERT_EQ(expected.size(), 4u);  // CC apart: random; CC1: MF-BO, BO, random
  const std::regex row("<tr data-requirement=\"([^\"]*)\"><td class=\"l\">(?:<a [^>]*>[^<]*</a>)?</td><td class=\"l\">"
                       "([^<]*)</td><td>([^<]*)</td><td>([^<]*)</td><td>([^<]*)</td><td>([^<]*)</td><td>([^<]*)</td></tr>");
  const std::string s = section();
  std::map<std::pair<std::string, std::string>, Cells> shown;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), row); it != std::sregex_iterator(); ++it)
    shown[{(*it)[1], (*it)[2]}] = {(*it)[3], (*it)[4], (*it)[5], (*it)[6], (*it)[7]};
  EXPECT_EQ(shown, expected);
  // The campaigns falsify CC1 and not the other (what the rest of the test relies on).
  EXPECT_EQ(expected.at({"CC apart", "random"}).at(0), "0/2");
  EXPECT_NE(expected.at({"CC1", "random"}).at(0).substr(0, 2), "0/");
}

TEST(ReportRequirements, TheBestFalsifyingInputIsTheLowestTopLevelRobustness) {
  // The minimum over every campaign, method and seed of the requirement.
  const Row *best = nullptr;
  std::string in;
  const auto all = campaigns();
  for (const auto &c : all)
    if (c.requirement == "CC1")
      for (const auto &r : c.rows)
        if (r.ok && r.level == c.top && (!best || r.robustness < best->robustness)) {
          best = &r;
          in = c.name;
        }
  ASSERT_TRUE(best);
  ASSERT_LT(best->robustness, 0);
  const std::string e = entry("CC1");
  EXPECT_NE(e.find("data-violated=\"true\""), std::string::npos);
  char rho[32];
  std::snprintf(rho, sizeof rho, "%.4f", best->robustness);
  EXPECT_NE(e.find("the lowest top-level robustness over 7 run(s) of 3 method(s), <b>" + std::string(rho) + "</b>"),
            std::string::npos)
      << e.substr(0, 600);
  EXPECT_NE(e.find("found by <b>" + best->label + "</b>, seed <b>" + std::to_string(best->seed) + "</b> (evaluation " +
                   std::to_string(best->index) + " of campaign <code>" + in + "</code>)"),
            std::string::npos)
      << e.substr(0, 600);
  // Drawn: both inputs, then what CC1 compares, y5 - y4, against its 40.
  const size_t throttle = e.find(">input: throttle</text>"), brake = e.find(">input: brake</text>"),
               gap = e.find(">y5 - y4</text>");
  ASSERT_NE(throttle, std::string::npos);
  ASSERT_NE(brake, std::string::npos);
  ASSERT_NE(gap, std::string::npos);
  EXPECT_LT(throttle, brake);
  EXPECT_LT(brake, gap);
  EXPECT_NE(e.find("threshold \u2264 40</text>", gap), std::string::npos);
  size_t svgs = 0;
  for (size_t at = e.find("<svg"); at != std::string::npos; at = e.find("<svg", at + 1)) ++svgs;
  EXPECT_EQ(svgs, 3u);
  // The episode drawn is that evaluation's (its campaign's worst_trace.json).
  const json worst = config::load_json_file(requirements_page().dir / in / "worst_trace.json");
  EXPECT_EQ(worst.at("label"), best->label);
  EXPECT_EQ(worst.at("seed"), best->seed);
  EXPECT_EQ(worst.at("evaluation"), best->index);
}

TEST(ReportRequirements, ARequirementWithoutAViolationSaysSo) {
  double lowest = 1e300;
  for (const auto &c : campaigns())
    if (c.requirement == "CC apart")
      for (const auto &r : c.rows)
        if (r.ok && r.level == c.top) lowest = std::min(lowest, r.robustness);
  ASSERT_GE(lowest, 0);
  const std::string e = entry("CC apart");
  EXPECT_NE(e.find("data-violated=\"false\""), std::string::npos);
  EXPECT_NE(e.find(": no violation</h3>"), std::string::npos);
  char rho[32];
  std::snprintf(rho, sizeof rho, "%.4f", lowest);
  EXPECT_NE(e.find("No violation in 2 run(s) of 1 method(s): the lowest top-level robustness is <b>" + std::string(rho) +
                   "</b>"),
            std::string::npos)
      << e;
  EXPECT_EQ(e.find("<svg"), std::string::npos) << "nothing falsified: nothing drawn";
}

TEST(ReportRequirements, ACampaignWithAnEmptyExperimentIsItsOwnRequirementUnderItsName) {
  // The suite's results with one CC1 campaign's experiment emptied: it is
  // counted under its name, in a section of its own that its rows link to.
  std::vector<ReportInput> inputs = load_report_inputs(requirements_page().dir);
  bool emptied = false;
  for (auto &in : inputs)
    if (in.record.campaign.name == "cc1-random") in.record.campaign.experiment = "", emptied = true;
  ASSERT_TRUE(emptied);
  const std::string html = render_report(inputs);
  std::smatch link;
  ASSERT_TRUE(std::regex_search(html, link, std::regex("<tr data-requirement=\"cc1-random\"><td class=\"l\"><a href=\"#([^\"]*)\">cc1-random</a>")))
      << html.substr(html.find("<table class=\"falsification\">"), 2000);
  ASSERT_FALSE(link[1].str().empty());
  EXPECT_NE(html.find("<section id=\"" + link[1].str() + "\">\n<h2>cc1-random</h2>"), std::string::npos);
  EXPECT_EQ(html.find("<h2></h2>"), std::string::npos);
  // CC1 keeps its other campaign, linked to a section of its own.
  ASSERT_TRUE(std::regex_search(html, link, std::regex("<tr data-requirement=\"CC1\"><td class=\"l\"><a href=\"#([^\"]*)\">CC1</a>")));
  EXPECT_NE(html.find("<section id=\"" + link[1].str() + "\">\n<h2>CC1</h2>"), std::string::npos);
}

TEST(ReportRequirements, ACampaignWithoutInputSignalsHasNoSuchSection) {
  const std::string &html = test::report_page().html;
  EXPECT_EQ(html.find("class=\"requirements\""), std::string::npos);
  EXPECT_EQ(html.find("<section id="), std::string::npos);
}

}  // namespace
}  // namespace mfal::campaign
