// The worst-trace chart of the report, checked on its SVG: threshold,
// window and end labels never overlap; the window of a bounded temporal
// operator is shaded over exactly the rows it reads (also past the end of
// the trace); an episode that terminated early is marked where it ended
// and one that ran its course is not; the parameters keep the campaign's
// order. And the text helpers it rests on.
#include "report/comparisons.hpp"
#include "report/episode.hpp"
#include "report/predicate_text.hpp"
#include "report/report.hpp"
#include "report/svg_plot.hpp"
#include "report/worst_trace_chart.hpp"

#include "svg_elements.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mfal::campaign {
namespace {

using nlohmann::json;

// 100 rows at 0.02 s of at most 150 steps (3 s): x from -1.5 to 1.5, theta
// from 0 to 0.99. The predicates put thresholds 1 and 1.02 on x a hair
// apart.
json worst(bool truncated) {
  json rows = json::array();
  for (int k = 0; k < 100; ++k) rows.push_back({-1.5 + 3.0 * k / 99.0, k / 100.0});
  return {{"label", "MF-BO"},
          {"seed", 3},
          {"evaluation", 7},
          {"level", 1},
          {"robustness", -0.5},
          {"replayed_robustness", -0.5},
          {"formula", "f"},
          {"predicates", {"always[20,60] abs(x) <= 1", "always x < 1.02", "eventually[10,200] theta > 0.5"}},
          {"trace",
           {{"signals", {"x", "theta"}},
            {"signal_values", rows},
            {"time_step", 0.02},
            {"terminated_at", truncated ? json() : json(99)},
            {"truncated", truncated},
            {"step_limit", 150},
            {"params", {{"a", 2.0}, {"b", 1.0}, {"fixed", 3.0}}},
            {"param_names", {"fixed", "a", "b"}}}}};
}

using mfal::test::SvgElement;
using mfal::test::svgs_of;

std::vector<SvgElement> of_class(const std::vector<SvgElement> &chart, const std::string &cls) {
  std::vector<SvgElement> out;
  for (const auto &e : chart)
    if (e.attr("class") == cls) out.push_back(e);
  return out;
}

// Where the chart puts x: from its plot rectangle and the x range [x0, x1].
double px(const std::vector<SvgElement> &chart, double x, double x0, double x1) {
  const SvgElement plot = of_class(chart, "plot").at(0);
  return plot.num("x") + (x - x0) / (x1 - x0) * plot.num("width");
}

TEST(WorstTraceChart, LabelsNeverOverlap) {
  const json w = worst(false);
  const auto svgs = svgs_of(worst_trace_section(w, Episode(w), {"a", "b"}));
  ASSERT_EQ(svgs.size(), 2u);  // x and theta
  for (const auto &chart : svgs) {
    std::vector<SvgElement> labels;
    for (const char *cls : {"rulelabel", "windowlabel", "markerlabel"})
      for (const auto &e : of_class(chart, cls)) labels.push_back(e);
    auto extent = [](const SvgElement &e) {
      const double w = label_width(e.node.data().size(), 10), x = e.num("x");
      return e.attr("text-anchor") == "end" ? std::make_pair(x - w, x) : std::make_pair(x, x + w);
    };
    for (size_t i = 0; i < labels.size(); ++i)
      for (size_t j = i + 1; j < labels.size(); ++j) {
        const auto a = extent(labels[i]), b = extent(labels[j]);
        const bool apart_x = a.second <= b.first || b.second <= a.first;
        const bool apart_y = std::abs(labels[i].num("y") - labels[j].num("y")) >= 10;
        EXPECT_TRUE(apart_x || apart_y) << "'" << labels[i].node.data() << "' overlaps '" << labels[j].node.data() << "'";
      }
  }
  // The x chart has all three thresholds (abs gives -1 too).
  EXPECT_EQ(of_class(svgs[0], "rulelabel").size(), 3u);
}

TEST(WorstTraceChart, BoundedWindowsAreShadedOverTheirRows) {
  const json w = worst(false);
  const auto svgs = svgs_of(worst_trace_section(w, Episode(w), {"a", "b"}));
  ASSERT_EQ(svgs.size(), 2u);
  // x: always[20,60] reads rows 20..60 = 0.4..1.2 s of an axis that runs to
  // the step limit, 3 s; "always x < 1.02" is the whole trace: no window.
  const auto xw = of_class(svgs[0], "window");
  ASSERT_EQ(xw.size(), 1u);
  EXPECT_NEAR(xw[0].num("x"), px(svgs[0], 0.4, 0, 3.0), 0.06);
  EXPECT_NEAR(xw[0].num("x") + xw[0].num("width"), px(svgs[0], 1.2, 0, 3.0), 0.11);
  EXPECT_NE(of_class(svgs[0], "windowlabel").at(0).node.data().find("always[20,60] = 0.4\u20131.2 s"),
            std::string::npos);
  // theta: eventually[10,200] runs past the end (row 99): the axis reaches 4 s.
  const auto tw = of_class(svgs[1], "window");
  ASSERT_EQ(tw.size(), 1u);
  EXPECT_NEAR(tw[0].num("x"), px(svgs[1], 0.2, 0, 4.0), 0.06);
  const SvgElement plot = of_class(svgs[1], "plot").at(0);
  EXPECT_NEAR(tw[0].num("x") + tw[0].num("width"), plot.num("x") + plot.num("width"), 0.11);
}

TEST(WorstTraceChart, AnEarlyEndIsMarkedWhereItEnded) {
  const json ended = worst(false), ran = worst(true);
  const auto early = svgs_of(worst_trace_section(ended, Episode(ended), {"a", "b"}));
  const auto x_marker = of_class(early[0], "marker");
  ASSERT_EQ(x_marker.size(), 1u);
  // The axis runs on to the step limit (3 s), so the steps it never ran show.
  EXPECT_NEAR(x_marker[0].num("x1"), px(early[0], 1.98, 0, 3.0), 0.06);
  EXPECT_EQ(of_class(early[0], "markerlabel").at(0).node.data(), "episode ended at step 99 (1.98 s) of 150");
  // On the theta chart the window runs on to 4 s.
  EXPECT_NEAR(of_class(early[1], "marker").at(0).num("x1"), px(early[1], 1.98, 0, 4.0), 0.06);
  // An episode cut at its step limit ran its course: no marker, and the x
  // axis ends with the trace (the x window's end is where it was).
  const auto full = svgs_of(worst_trace_section(ran, Episode(ran), {"a", "b"}));
  for (const auto &chart : full) EXPECT_TRUE(of_class(chart, "marker").empty());
  const auto xw = of_class(full[0], "window").at(0);
  EXPECT_NEAR(xw.num("x") + xw.num("width"), px(full[0], 1.2, 0, 1.98), 0.11);
}

TEST(WorstTraceChart, TheSearchedInputsHaveTheirOwnChart) {
  json w = worst(true);
  w["predicates"] = {"always x < 1.02"};
  EXPECT_EQ(svgs_of(worst_trace_section(w, Episode(w), {"a"})).size(), 1u);  // theta is not in the formula
  w["trace"]["input_names"] = {"theta", "not-a-signal"};
  const std::string html = worst_trace_section(w, Episode(w), {"a"});
  const auto drawn = svgs_of(html);
  ASSERT_EQ(drawn.size(), 2u);
  // The outputs first, then the inputs under their own heading, in one chart
  // whose legend names each input (an input the formula reads moves there too).
  const size_t heading = html.find("<h4>Input signals</h4>");
  ASSERT_NE(heading, std::string::npos);
  EXPECT_LT(html.find(">x<"), heading);
  const auto legend = of_class(drawn[1], "legend");
  ASSERT_EQ(legend.size(), 1u);
  EXPECT_EQ(legend[0].node.data(), "theta");
  w["predicates"] = {"always x < 1.02", "always theta < 0.2"};
  const auto both = svgs_of(worst_trace_section(w, Episode(w), {"a"}));
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(of_class(both[0], "legend").size(), 0u);
  EXPECT_EQ(of_class(both[1], "legend").at(0).node.data(), "theta");
}

TEST(WorstTraceChart, ParametersInTheCampaignsOrder) {
  const json w = worst(false);
  const std::string a_first = worst_trace_section(w, Episode(w), {"a", "b"});
  EXPECT_NE(a_first.find("<code>a = 2.0000</code>, <code>b = 1.0000</code>, <code>fixed = 3.0000</code>"),
            std::string::npos)
      << a_first;
  const std::string b_first = worst_trace_section(w, Episode(w), {"b"});
  EXPECT_NE(b_first.find("<code>b = 1.0000</code>, <code>fixed = 3.0000</code>, <code>a = 2.0000</code>"),
            std::string::npos)
      << b_first;
}

// The summary and the experiment's section draw one campaign's worst trace
// from one reading; another campaign's, even an equal one, is its own.
TEST(WorstTraceChart, EachCampaignsWorstTraceIsReadOnce) {
  ReportInput a, b;
  a.worst_trace = b.worst_trace = worst(false);
  b.worst_trace["trace"]["signal_values"][0][0] = 7.0;
  Episodes episodes;
  const Episode &first = episodes.worst_of(a);
  EXPECT_EQ(&episodes.worst_of(a), &first);
  const Episode &other = episodes.worst_of(b);
  EXPECT_NE(&other, &first);
  EXPECT_EQ(first.rows.at(0).at(0), -1.5);
  EXPECT_EQ(other.rows.at(0).at(0), 7.0);
}

TEST(WorstTraceChart, PredicateWindows) {
  const auto nested = predicate_window("always[0,10] eventually[2,5] abs(x) <= 1");
  ASSERT_TRUE(nested);
  EXPECT_EQ(nested->from, 2u);
  EXPECT_EQ(nested->to, std::optional<size_t>(15));
  EXPECT_EQ(nested->operators, "always[0,10] eventually[2,5]");
  const auto open = predicate_window("not eventually[3,inf] (x > 1)");
  ASSERT_TRUE(open);
  EXPECT_EQ(open->from, 3u);
  EXPECT_FALSE(open->to);
  const auto late = predicate_window("always[1000,1000] (abs(x) <= 0.1 and abs(angle) <= 0.78)");
  ASSERT_TRUE(late);
  EXPECT_EQ(late->from, 1000u);
  EXPECT_EQ(late->to, std::optional<size_t>(1000));
  EXPECT_FALSE(predicate_window("always abs(x) <= 1"));        // the whole trace
  EXPECT_FALSE(predicate_window("always eventually[0,5] x > 0"));  // slides over the whole trace
  EXPECT_FALSE(predicate_window("x until[1,2] y > 0"));
  EXPECT_FALSE(predicate_window("x > 0"));
}

TEST(WorstTraceChart, MentionsWholeNamesOnly) {
  EXPECT_TRUE(mentions("abs(x) <= 1", "x"));
  EXPECT_FALSE(mentions("max_x < 1", "x"));
  EXPECT_FALSE(mentions("x2 < 1", "x"));
  EXPECT_TRUE(mentions("\"leg 0\" < 1", "leg 0"));
}

// Signal `signal`'s thresholds in `predicates` over `signals`.
std::vector<double> thresholds_of(const std::vector<std::string> &predicates, const std::vector<std::string> &signals,
                                  size_t signal) {
  return thresholds(comparisons(predicates, signals), signal);
}

TEST(WorstTraceChart, ThresholdsAreTheConstantsBoundingTheSignalAlone) {
  const std::vector<std::string> x_x2 = {"x", "x2"};
  EXPECT_EQ(thresholds_of({"abs(x) <= 1", "x < 1.02", "x2 > 7"}, x_x2, 0), (std::vector<double>{-1, 1, 1.02}));
  EXPECT_EQ(thresholds_of({"abs(x) <= 1", "x < 1.02", "x2 > 7"}, x_x2, 1), (std::vector<double>{7}));
  // A digit that ends a name is no constant: "x1 <= 0.8" compares x1 with 0.8 only.
  EXPECT_EQ(thresholds_of({"always x1 <= 0.8", "x1 > 0.1 and 2 < x1"}, {"x1"}, 0), (std::vector<double>{0.1, 0.8, 2}));
  // A quoted name, as the STL plugin writes one that is no identifier.
  EXPECT_EQ(thresholds_of({"always \"leg 0\" < 1"}, {"leg 0"}, 0), (std::vector<double>{1}));
}

// Where reading the numbers beside a comparison in any predicate that
// mentions the signal (the charts' earlier way) marked what the predicate
// does not bound the signal by.
TEST(WorstTraceChart, ThresholdsOfOneComparisonStayOnItsSignal) {
  const std::vector<std::string> xy = {"x", "y"};
  // Another signal's constant in the same predicate: that one's, not x's (was 1 and 2 on x).
  EXPECT_EQ(thresholds_of({"always (x < 1 and y > 2)"}, xy, 0), (std::vector<double>{1}));
  EXPECT_EQ(thresholds_of({"always (x < 1 and y > 2)"}, xy, 1), (std::vector<double>{2}));
  // abs() on another signal gives y's bound no second sign (was -3, -1, 1, 3 on y).
  EXPECT_EQ(thresholds_of({"always (abs(x) <= 1 and y < 3)"}, xy, 1), (std::vector<double>{3}));
  // A bound on a difference is none on either signal (was 40 on both): the
  // requirement's summary draws y - x against it.
  EXPECT_TRUE(thresholds_of({"always y - x <= 4e+01"}, xy, 0).empty());
  EXPECT_TRUE(thresholds_of({"always y - x <= 4e+01"}, xy, 1).empty());
  // A constant bound is its whole value (was 0.005, its first number).
  EXPECT_EQ(thresholds_of({"always x < 5e-03 + 3e-02"}, xy, 0), (std::vector<double>{5e-03 + 3e-02}));
}

}  // namespace
}  // namespace mfal::campaign
