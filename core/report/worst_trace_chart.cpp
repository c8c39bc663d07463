#include "report/worst_trace_chart.hpp"

#include "report/predicate_text.hpp"
#include "report/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace mfal::campaign {

using nlohmann::json;

namespace {

// The names of the parameters: the searched ones in the campaign's order,
// then the fixed rest in the simulator's.
std::vector<std::string> parameter_order(const json &trace, const std::vector<std::string> &searched) {
  std::vector<std::string> names;
  for (const auto &n : searched)
    if (trace.at("params").contains(n)) names.push_back(n);
  std::vector<std::string> rest = trace.value("param_names", std::vector<std::string>());
  if (rest.empty())  // written before traces recorded their order
    for (const auto &[k, v] : trace.at("params").items()) rest.push_back(k);
  for (const auto &n : rest)
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  return names;
}

}  // namespace

std::vector<double> thresholds(const std::vector<Comparison> &compared, size_t signal) {
  std::vector<double> out;
  for (const Comparison &c : compared) {
    const auto lone = c.read.lone_signal();
    if (!lone || lone->signal != signal || !c.bound.constant()) continue;
    const double v = c.bound.value({});
    out.push_back(v);
    if (lone->absolute && v != 0) out.push_back(-v);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string worst_trace_section(const json &w, const Episode &e, const std::vector<std::string> &searched) {
  return trace_section(w, e, searched, "The worst counterexample (lowest top-level robustness)");
}

std::string trace_section(const json &w, const std::vector<std::string> &searched, const std::string &heading) {
  return trace_section(w, Episode(w), searched, heading);
}

std::string trace_section(const json &w, const Episode &e, const std::vector<std::string> &searched,
                          const std::string &heading) {
  std::ostringstream os;
  const json &t = w.at("trace");
  const auto &names = e.names;
  const auto &rows = e.rows;
  os << "<h3>" << xml_escape(heading) << "</h3>\n";
  os << "<p class=\"sys\">" << xml_escape(w.at("label").get<std::string>()) << ", seed " << w.at("seed")
     << ", evaluation " << w.at("evaluation") << ": robustness <b>" << fixed_number(w.at("robustness").get<double>(), 4)
     << "</b> (replayed: " << fixed_number(w.at("replayed_robustness").get<double>(), 4) << "). Parameters: ";
  const auto order = parameter_order(t, searched);
  for (size_t i = 0; i < order.size(); ++i)
    os << (i ? ", " : "") << "<code>" << xml_escape(order[i]) << " = " << fixed_number(t.at("params").at(order[i]).get<double>(), 4)
       << "</code>";
  os << "</p>\n<div class=\"grid\">\n";
  // The input signals the search chose get a chart of their own, after the outputs.
  const std::vector<size_t> inputs = e.input_columns();
  std::vector<size_t> shown = e.mentioned_outputs();
  if (shown.empty())
    for (size_t i = 0; i < names.size() && shown.size() < 4; ++i)
      if (std::find(inputs.begin(), inputs.end(), i) == inputs.end()) shown.push_back(i);
  // Terminated before its step limit (a truncated episode ran its course).
  const bool ended_early = t.contains("terminated_at") && !t.at("terminated_at").is_null() && !t.value("truncated", false);
  size_t colour = 0;
  // Signal column i over the episode, in the next colour.
  auto series_of = [&](size_t i) {
    Series s;
    s.colour = palette(colour++);
    for (size_t k = 0; k < rows.size(); ++k) {
      s.x.push_back(e.time(k));
      s.y.push_back(rows[k].at(i));
    }
    return s;
  };
  for (size_t i : shown) {
    LineChart chart(names[i], e.x_label(), names[i], 370, 220);
    chart.add(series_of(i));
    for (double th : thresholds(e.compared, i)) chart.add_rule({th, "threshold " + short_number(th), "#dc2626"});
    std::vector<size_t> reading;  // the predicates that mention it
    for (size_t p = 0; p < e.predicates.size(); ++p)
      if (mentions(e.predicates[p], names[i])) reading.push_back(p);
    shade_windows(chart, e, reading);
    if (ended_early) {
      const size_t end = t.at("terminated_at").get<size_t>(), limit = t.value("step_limit", size_t{0});
      std::string label = "episode ended at step " + std::to_string(end);
      if (e.dt > 0) label += " (" + short_number(e.time(end)) + " s)";
      if (limit > end) label += " of " + std::to_string(limit);
      chart.add_marker({e.time(end), label, "#111827"});
      chart.include_x(e.time(limit));  // the steps it did not run
    }
    os << chart.svg();
  }
  if (!inputs.empty()) {
    os << "</div>\n<h4>Input signals</h4>\n<div class=\"grid\">\n";
    LineChart chart("input signals", e.x_label(), "value", 370, 220);
    for (size_t i : inputs) {
      Series s = series_of(i);
      s.name = names[i];
      chart.add(std::move(s));
    }
    os << chart.svg();
  }
  os << "</div>\n<p class=\"note\">Dashed red lines: constants the specification's predicates compare these signals "
        "with. Shaded: the rows a bounded temporal operator reads (always[a,b], eventually[a,b], in steps). Dark line: "
        "where the episode ended before its step limit (the axis runs on to the limit); the specification reads its "
        "last row for the rest.</p>\n";
  return os.str();
}

}  // namespace mfal::campaign
