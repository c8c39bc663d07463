// The comparisons the report reads from a specification's text, on the
// normalised texts the STL plugin gives the ARCH-COMP requirements, each
// side's value checked by hand; and the falsifying input's charts drawn
// from them, read back from the SVG: the input first, then the compared
// expression's values and its threshold where the axis puts them.
#include "report/comparisons.hpp"
#include "report/requirement_summary.hpp"

#include "svg_elements.hpp"

#include <gtest/gtest.h>

#include <regex>

namespace mfal::campaign::comparisons_test {

using nlohmann::json;

TEST(Comparisons, ReadsEachSideAsAnExpressionOverTheSignals) {
  const std::vector<std::string> signals = {"y4", "y5", "mu"};
  const auto cc = comparisons({"always[0,1000] y5 - y4 <= 4e+01"}, signals);
  ASSERT_EQ(cc.size(), 1u);
  EXPECT_EQ(cc[0].read.text(), "y5 - y4");
  EXPECT_EQ(cc[0].op, "<=");
  ASSERT_TRUE(cc[0].bound.constant());
  EXPECT_DOUBLE_EQ(cc[0].bound.value({}), 40.0);
  EXPECT_DOUBLE_EQ(cc[0].read.value({1.5, 7.0, 0.0}), 5.5);
  EXPECT_EQ(cc[0].predicate, 0u);

  // A constant on the left: seen from the signal's side the comparison flips.
  const auto flipped = comparisons({"x", "always[1100,5000] (not (8e-03 > abs(mu)))"}, signals);
  ASSERT_EQ(flipped.size(), 1u);
  EXPECT_EQ(flipped[0].read.text(), "abs(mu)");
  EXPECT_EQ(flipped[0].op, "<");
  EXPECT_EQ(flipped[0].predicate, 1u);
  EXPECT_DOUBLE_EQ(flipped[0].read.value({0, 0, -0.25}), 0.25);

  // Precedence, unary minus and parentheses.
  const auto arith = comparisons({"-y4 + 2 * (y5 - 1) / 4 > -3e-1"}, signals);
  ASSERT_EQ(arith.size(), 1u);
  EXPECT_DOUBLE_EQ(arith[0].read.value({1.0, 5.0, 0.0}), -1.0 + 2.0 * 4.0 / 4.0);
  EXPECT_DOUBLE_EQ(arith[0].bound.value({}), -0.3);
}

TEST(Comparisons, BoundsThatReadSignalsAndTheLogicAroundThem) {
  const std::vector<std::string> signals = {"Pos", "Ref"};
  // NN's requirement: both comparisons draw abs(Pos - Ref), against a bound that reads Ref.
  const auto nn = comparisons({"always[100,3700] ((abs(Pos - Ref) > 5e-03 + 3e-02 * abs(Ref)) implies "
                               "(eventually[0,200] always[0,100] not (5e-03 + 3e-02 * abs(Ref) <= abs(Pos - Ref))))"},
                              signals);
  ASSERT_EQ(nn.size(), 2u);
  for (const auto &c : nn) {
    EXPECT_EQ(c.read.text(), "abs(Pos - Ref)");
    EXPECT_EQ(c.bound.text(), "5e-03 + 3e-02 * abs(Ref)");
    EXPECT_FALSE(c.bound.constant());
    EXPECT_DOUBLE_EQ(c.bound.value({0.0, -2.0}), 0.005 + 0.06);
  }
  EXPECT_EQ(nn[0].op, ">");
  EXPECT_EQ(nn[1].op, ">=");
  // Conjunctions inside one predicate: each comparison on its own.
  const auto band = comparisons({"eventually[100,150] always[0,50] (Pos > 1.75 and Pos < 2.25)"}, signals);
  ASSERT_EQ(band.size(), 2u);
  EXPECT_DOUBLE_EQ(band[0].bound.value({}), 1.75);
  EXPECT_DOUBLE_EQ(band[1].bound.value({}), 2.25);
  EXPECT_EQ(band[1].op, "<");
}

TEST(Comparisons, LeavesOutWhatItCannotRead) {
  const std::vector<std::string> signals = {"x", "x1"};
  EXPECT_TRUE(comparisons({"always sin(x) < 1"}, signals).empty());     // a function it does not know
  EXPECT_TRUE(comparisons({"always x < limit"}, signals).empty());      // a name that is no signal
  EXPECT_TRUE(comparisons({"always 1 < 2"}, signals).empty());          // no signal at all
  EXPECT_TRUE(comparisons({"always (x + ) < 2"}, signals).empty());     // not an expression
  const auto named = comparisons({"always x1 <= 0.8"}, signals);        // "x1" is a name, not x and 1
  ASSERT_EQ(named.size(), 1u);
  EXPECT_EQ(named[0].read.text(), "x1");
}

using mfal::test::SvgElement;
using mfal::test::svgs_of;
std::string title_of(const std::vector<SvgElement> &svg) {
  for (const auto &e : svg)
    if (e.attr("class") == "title") return e.node.data();
  return "";
}
// The value at pixel row `y`, from the chart's y tick labels (end-anchored, left of the plot).
double value_at(const std::vector<SvgElement> &svg, double y) {
  std::vector<std::pair<double, double>> ticks;  // (pixel, value)
  for (const auto &e : svg)
    if (e.attr("class") == "tick" && e.attr("text-anchor") == "end")
      ticks.push_back({std::stod(e.attr("y")) - 4.0, std::stod(e.node.data())});
  EXPECT_GE(ticks.size(), 2u);
  if (ticks.size() < 2) return std::nan("");
  const auto [p0, v0] = ticks.front();
  const auto [p1, v1] = ticks.back();
  return v0 + (y - p0) / (p1 - p0) * (v1 - v0);
}

// 101 rows at 0.1 s: the input u steps from 0 to 1 at 5 s, y5 - y4 = row / 2.
json episode() {
  json rows = json::array();
  for (int k = 0; k <= 100; ++k) rows.push_back({k < 50 ? 0.0 : 1.0, 3.0, 3.0 + k / 2.0});
  return {{"label", "MF-BO"},
          {"seed", 4},
          {"evaluation", 9},
          {"robustness", -10.0},
          {"formula", "f"},
          {"predicates", {"always[0,60] y5 - y4 <= 4e+01"}},
          {"trace",
           {{"signals", {"u", "y4", "y5"}},
            {"input_names", {"u"}},
            {"signal_values", rows},
            {"time_step", 0.1},
            {"params", json::object()}}}};
}

TEST(FalsifyingInputCharts, TheInputThenTheComparedExpressionAgainstItsThreshold) {
  const auto svgs = svgs_of(falsifying_input_charts(Episode(episode())));
  ASSERT_EQ(svgs.size(), 2u);  // u, then y5 - y4 (y4 and y5 alone are not compared with anything)
  EXPECT_EQ(title_of(svgs[0]), "input: u");
  EXPECT_EQ(title_of(svgs[1]), "y5 - y4");
  // The threshold rule at 40, labelled with its comparison.
  std::vector<SvgElement> rules, labels;
  for (const auto &e : svgs[1]) {
    if (e.attr("class") == "rule") rules.push_back(e);
    if (e.attr("class") == "rulelabel") labels.push_back(e);
  }
  ASSERT_EQ(rules.size(), 1u);
  EXPECT_NEAR(value_at(svgs[1], std::stod(rules[0].attr("y1"))), 40.0, 0.05);
  ASSERT_EQ(labels.size(), 1u);
  EXPECT_EQ(labels[0].node.data(), "threshold \u2264 40");
  EXPECT_TRUE(std::none_of(svgs[0].begin(), svgs[0].end(), [](const SvgElement &e) { return e.attr("class") == "rule"; }));
  // The expression's values, drawn as far as the specification reads: the
  // line ends at row 60's y5 - y4 = 30 (6 s of the 10 s run).
  std::string path;
  for (const auto &e : svgs[1])
    if (e.name == "path" && e.attr("class").find("line") != std::string::npos) path = e.attr("d");
  const std::regex last_point(R"(([-0-9.]+),([-0-9.]+)\s*$)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(path, m, last_point)) << path.substr(0, 200);
  EXPECT_NEAR(value_at(svgs[1], std::stod(m[2].str())), 30.0, 0.3);
  // always[0,60] reads rows 0..60: 0-6 s.
  bool window = false;
  for (const auto &e : svgs[1])
    if (e.attr("class") == "windowlabel") window = e.node.data().find("always[0,60] = 0\u20136 s") != std::string::npos;
  EXPECT_TRUE(window);
}

// The last point of a chart's line, as the value its y axis gives it.
double last_value(const std::vector<SvgElement> &svg) {
  std::string path;
  for (const auto &e : svg)
    if (e.name == "path" && e.attr("class").find("line") != std::string::npos) path = e.attr("d");
  std::smatch m;
  const std::regex last_point(R"(([-0-9.]+),([-0-9.]+)\s*$)");
  if (!std::regex_search(path, m, last_point)) return std::nan("");
  return value_at(svg, std::stod(m[2].str()));
}

TEST(FalsifyingInputCharts, DrawnAsFarAsTheSpecificationReads) {
  json w = episode();
  EXPECT_NE(falsifying_input_charts(Episode(w)).find("Drawn to row 60 (6 s) of 100"), std::string::npos);
  // Nested operators add up: 20 + 30 rows.
  w["predicates"] = {"always[0,20] eventually[0,30] y5 - y4 <= 4e+01"};
  EXPECT_NEAR(last_value(svgs_of(falsifying_input_charts(Episode(w)))[1]), 25.0, 0.3);
  // Unbounded (or open-ended) operators read to the end: every row drawn.
  for (const char *p : {"always y5 - y4 <= 4e+01", "always[0,20] eventually[0,inf] y5 - y4 <= 4e+01"}) {
    w["predicates"] = {p};
    const std::string html = falsifying_input_charts(Episode(w));
    EXPECT_EQ(html.find("Drawn to row"), std::string::npos) << p;
    EXPECT_NEAR(last_value(svgs_of(html)[1]), 50.0, 0.3) << p;
  }
}

TEST(FalsifyingInputCharts, WhatTheTextDoesNotExposeIsDrawnWithoutAThreshold) {
  json w = episode();
  w["predicates"] = {"always[0,60] sin(y5) <= 4e+01"};
  const std::string html = falsifying_input_charts(Episode(w));
  const auto svgs = svgs_of(html);
  ASSERT_EQ(svgs.size(), 2u);  // u, then y5, the signal the predicate names
  EXPECT_EQ(title_of(svgs[1]), "y5");
  EXPECT_TRUE(std::none_of(svgs[1].begin(), svgs[1].end(), [](const SvgElement &e) { return e.attr("class") == "rule"; }));
  EXPECT_NE(html.find("none could be read from it"), std::string::npos);
}

}  // namespace mfal::campaign::comparisons_test
