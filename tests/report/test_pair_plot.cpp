// The report's parameter-space view, checked on its SVG for a hand-made
// three-parameter campaign: one panel per pair in the lower triangle, every
// evaluation at its coordinates in every panel, failures and safe points in
// their colour families, top and lower levels told apart, the distinct
// confirmed counterexamples circled, the refuted ones crossed, a legend;
// every parameter paired at a readable size; thinning keeps every failure;
// one parameter gives no view.
#include "report/pair_plot.hpp"

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>

namespace mfal::campaign {
namespace {

using nlohmann::json;
using boost::property_tree::ptree;

Evaluation evaluation(size_t index, uint32_t level, std::vector<double> x, double robustness,
                      Phase phase = Phase::search, std::optional<size_t> confirms = std::nullopt) {
  Evaluation e;
  e.index = index;
  e.request.phase = phase;
  e.request.level = level;
  e.request.x = std::move(x);
  e.request.confirms = confirms;
  e.result.robustness = robustness;
  e.result.cost = level ? 10.0 : 1.0;
  return e;
}

// Parameters in the campaign's order c in [100, 200], a in [0, 1], b in
// [-10, 10]: panels follow that order, each axis its own box.
CampaignRecord record() {
  CampaignRecord rec;
  rec.campaign = parse_campaign(json::parse(R"J({"system": {"levels": ["lo", "hi"],
      "specification": {"formula": "always (y >= 0)"}}})J"),
                                "/tmp/c.json");
  rec.system.param_names = {"c", "a", "b"};
  rec.system.lower = {100, 0, -10};
  rec.system.upper = {200, 1, 10};
  rec.system.simulators = {"lo", "hi"};
  rec.system.costs = {1, 10};
  RunRecord run{"MF-BO", MethodKind::mfbo, 0, {}};
  run.evaluations = {
      evaluation(0, 0, {150, 0.25, 5}, -1.0, Phase::initial),       // a lower-level failure ...
      evaluation(1, 1, {120, 0.5, -5}, 2.0, Phase::initial),        // a safe top-level point
      evaluation(2, 1, {150, 0.25, 5}, -0.5, Phase::confirm, 0),    // ... confirmed
      evaluation(3, 0, {190, 0.9, 0}, 3.0),                    // a safe lower-level point
  };
  Evaluation failed = evaluation(4, 1, {110, 0.1, 1}, 0.0);    // no robustness: not drawn
  failed.result.failure = evaluation::Failure{evaluation::FailureReason::crash, "boom"};
  failed.result.robustness = NAN;
  run.evaluations.push_back(failed);
  rec.runs.push_back(run);
  return rec;
}

struct PanelElement {
  std::string name;
  const ptree *node;
  std::string attr(const std::string &a) const { return node->get<std::string>("<xmlattr>." + a, ""); }
  double num(const std::string &a) const { return std::stod(attr(a)); }
};

std::vector<PanelElement> children(const ptree &tree, const std::string &name) {
  std::vector<PanelElement> out;
  for (const auto &[n, child] : tree)
    if (n == name) out.push_back({n, &child});
  return out;
}

TEST(PairPlot, OnePanelPerPairWithEveryPointInPlace) {
  const CampaignRecord rec = record();
  const std::string html = parameter_space_view({&rec});
  const auto a = html.find("<svg"), b = html.find("</svg>");
  ASSERT_NE(a, std::string::npos);
  std::istringstream in(html.substr(a, b + 6 - a));
  ptree tree;
  ASSERT_NO_THROW(boost::property_tree::read_xml(in, tree)) << html;
  std::vector<PanelElement> panels;
  for (const auto &g : children(tree.get_child("svg"), "g"))
    if (g.attr("class") == "panel") panels.push_back(g);
  ASSERT_EQ(panels.size(), 3u);  // (a, c), (b, c), (b, a)
  const std::vector<std::pair<size_t, size_t>> pairs{{0, 1}, {0, 2}, {1, 2}};  // (x, y) parameter indices
  const std::vector<std::string> label{"a against c", "b against c", "b against a"};
  for (size_t k = 0; k < 3; ++k) {
    const PanelElement &panel = panels[k];
    EXPECT_EQ(panel.attr("aria-label"), label[k]);
    const PanelElement plot = children(*panel.node, "rect").at(0);
    const auto [i, j] = pairs[k];
    std::vector<PanelElement> dots, rings;
    for (const auto &c : children(*panel.node, "circle")) (c.attr("class") == "ring" ? rings : dots).push_back(c);
    ASSERT_EQ(dots.size(), 4u) << "the failed evaluation has no robustness to draw";
    // Drawn lower level first, failures last: 3 (low, safe), 1 (top, safe), 0 (low, fail), 2 (top, fail).
    const std::vector<size_t> order{3, 1, 0, 2};
    for (size_t n = 0; n < 4; ++n) {
      const Evaluation &e = rec.runs[0].evaluations[order[n]];
      const double ux = (e.request.x[i] - rec.system.lower[i]) / (rec.system.upper[i] - rec.system.lower[i]);
      const double uy = (e.request.x[j] - rec.system.lower[j]) / (rec.system.upper[j] - rec.system.lower[j]);
      EXPECT_NEAR(dots[n].num("cx"), plot.num("x") + ux * plot.num("width"), 0.06);
      EXPECT_NEAR(dots[n].num("cy"), plot.num("y") + (1 - uy) * plot.num("height"), 0.06);
      const std::string cls = dots[n].attr("class");
      EXPECT_NE(cls.find(e.request.level == 1 ? " top " : " low "), std::string::npos) << cls;
      EXPECT_NE(cls.find(e.result.robustness < 0 ? " n" : " p"), std::string::npos) << cls;
    }
    // Shades relative to the 90th percentile of |robustness| (2 here):
    // -1 is half way (n2), -0.5 a quarter (n1), 3 past it (p3).
    EXPECT_NE(dots[2].attr("class").find(" n2"), std::string::npos) << dots[2].attr("class");
    EXPECT_NE(dots[3].attr("class").find(" n1"), std::string::npos) << dots[3].attr("class");
    EXPECT_NE(dots[0].attr("class").find(" p3"), std::string::npos) << dots[0].attr("class");
    // One distinct confirmed counterexample: circled at its point.
    ASSERT_EQ(rings.size(), 1u);
    EXPECT_NEAR(rings[0].num("cx"), dots[3].num("cx"), 1e-9);
    EXPECT_NEAR(rings[0].num("cy"), dots[3].num("cy"), 1e-9);
  }
  EXPECT_NE(html.find("4 evaluations of 1 run(s)."), std::string::npos) << html;
  EXPECT_NE(html.find("the 1 distinct confirmed counterexamples"), std::string::npos) << html;
}

TEST(PairPlot, RefutedLowerLevelCounterexamplesAreCrossedNotCircled) {
  CampaignRecord rec = record();
  rec.runs[0].evaluations[2].result.robustness = 0.5;  // the top level refutes evaluation 0
  const std::string html = parameter_space_view({&rec});
  const auto a = html.find("<svg"), b = html.find("</svg>");
  std::istringstream in(html.substr(a, b + 6 - a));
  ptree tree;
  ASSERT_NO_THROW(boost::property_tree::read_xml(in, tree));
  size_t panels = 0;
  for (const auto &g : children(tree.get_child("svg"), "g")) {
    if (g.attr("class") != "panel") continue;
    ++panels;
    std::vector<PanelElement> crosses;
    for (const auto &p : children(*g.node, "path"))
      if (p.attr("class") == "refuted") crosses.push_back(p);
    ASSERT_EQ(crosses.size(), 1u);
    for (const auto &c : children(*g.node, "circle")) EXPECT_NE(c.attr("class"), "ring");
    // The cross is centred on the lower-level point (drawn third: low safe, top safe, then it).
    std::vector<PanelElement> dots = children(*g.node, "circle");
    const double cx = dots[2].num("cx"), cy = dots[2].num("cy");
    EXPECT_EQ(crosses[0].attr("d").substr(0, 1), "M");
    double x1, y1, x2, y2;
    ASSERT_EQ(std::sscanf(crosses[0].attr("d").c_str(), "M%lf,%lf L%lf,%lf", &x1, &y1, &x2, &y2), 4);
    EXPECT_NEAR((x1 + x2) / 2, cx, 0.06);
    EXPECT_NEAR((y1 + y2) / 2, cy, 0.06);
  }
  EXPECT_EQ(panels, 3u);
  EXPECT_NE(html.find("the 1 lower-level counterexamples the top level refuted"), std::string::npos) << html;
  EXPECT_NE(html.find("the 0 distinct confirmed counterexamples"), std::string::npos) << html;
}

TEST(PairPlot, EveryParameterIsPairedAtAReadableSizeWithALegend) {
  CampaignRecord rec = record();
  rec.system.param_names = {"c", "a", "b", "d", "e", "f", "g"};
  rec.system.lower = {100, 0, -10, 0, 0, 0, 0};
  rec.system.upper = {200, 1, 10, 1, 1, 1, 1};
  for (auto &e : rec.runs[0].evaluations) e.request.x.resize(7, 0.5);
  const std::string html = parameter_space_view({&rec});
  const auto a = html.find("<svg"), b = html.find("</svg>");
  std::istringstream in(html.substr(a, b + 6 - a));
  ptree tree;
  ASSERT_NO_THROW(boost::property_tree::read_xml(in, tree));
  size_t panels = 0, legends = 0;
  for (const auto &g : children(tree.get_child("svg"), "g")) {
    if (g.attr("class") == "panel") {
      ++panels;
      EXPECT_GE(children(*g.node, "rect").at(0).num("width"), kMinPanel);
    } else if (g.attr("class") == "legend") {
      ++legends;
      EXPECT_EQ(children(*g.node, "g").size(), 5u);  // top fail, top safe, lower level, confirmed, refuted
    }
  }
  EXPECT_EQ(panels, 21u);  // 7 parameters: 7 * 6 / 2 pairs
  EXPECT_EQ(legends, 1u);
}

TEST(PairPlot, ThinningKeepsEveryFailure) {
  CampaignRecord rec = record();
  auto &ev = rec.runs[0].evaluations;
  ev.resize(4);
  for (size_t k = 0; k < 2 * kMaxPlottedPoints; ++k) {
    const double t = static_cast<double>(k) / (2.0 * kMaxPlottedPoints);
    ev.push_back(evaluation(ev.size(), 0, {100 + 100 * t, t, -10 + 20 * t}, k % 97 == 0 ? -0.1 : 1.0));
  }
  const std::string html = parameter_space_view({&rec});
  const std::string first_panel = html.substr(html.find("<g "), html.find("</g>") - html.find("<g "));
  size_t dots = 0, failures = 0;
  for (size_t at = first_panel.find("class=\"pt "); at != std::string::npos; at = first_panel.find("class=\"pt ", at + 1)) {
    ++dots;
    failures += first_panel.compare(first_panel.find(' ', first_panel.find(' ', at) + 1) + 1, 1, "n") == 0;
  }
  EXPECT_EQ(dots, kMaxPlottedPoints);
  size_t all_failures = 0;
  for (const auto &e : ev) all_failures += e.result.ok() && e.result.robustness < 0;
  EXPECT_EQ(failures, all_failures);
  EXPECT_NE(html.find(std::to_string(kMaxPlottedPoints) + " drawn: every counterexample"), std::string::npos);
}

TEST(PairPlot, NoViewForOneParameter) {
  CampaignRecord rec = record();
  rec.system.param_names = {"c"};
  rec.system.lower = {100};
  rec.system.upper = {200};
  for (auto &e : rec.runs[0].evaluations) e.request.x.resize(1);
  EXPECT_EQ(parameter_space_view({&rec}), "");
}

}  // namespace
}  // namespace mfal::campaign
