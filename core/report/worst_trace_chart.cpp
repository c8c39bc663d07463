#include "report/worst_trace_chart.hpp"

#include "report/svg_plot.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <regex>
#include <set>
#include <sstream>

namespace mfal::campaign {

using nlohmann::json;

namespace {

bool identifier_char(char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; }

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

std::string window_label(const Window &w, double dt, size_t last_row) {
  std::string text = w.operators;
  if (dt > 0) {
    const double to = static_cast<double>(w.to ? *w.to : last_row) * dt;
    text += " = " + short_number(static_cast<double>(w.from) * dt) + "\u2013" + short_number(to) + " s";
  }
  if (w.from > last_row) text += " (past the end: its last row)";
  return text;
}

bool mentions(const std::string &predicate, const std::string &signal) {
  if (signal.empty()) return false;
  for (size_t at = predicate.find(signal); at != std::string::npos; at = predicate.find(signal, at + 1)) {
    const size_t end = at + signal.size();
    if ((at == 0 || !identifier_char(predicate[at - 1])) && (end == predicate.size() || !identifier_char(predicate[end])))
      return true;
  }
  return false;
}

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

std::optional<Window> predicate_window(const std::string &predicate) {
  static const std::regex op(R"((?:\(|not\s+)*(always|eventually)(?:\[([0-9]+),([0-9]+|inf)\])?\s*)");
  Window w;
  bool any = false, open_end = false;
  size_t to = 0;
  std::smatch m;
  for (auto it = predicate.cbegin();
       std::regex_search(it, predicate.cend(), m, op, std::regex_constants::match_continuous); it = m[0].second) {
    any = true;
    w.operators += (w.operators.empty() ? "" : " ") + m[1].str();
    if (!m[2].matched) {
      open_end = true;
      continue;
    }
    w.operators += "[" + m[2].str() + "," + m[3].str() + "]";
    w.from += std::stoul(m[2].str());
    if (m[3].str() == "inf") open_end = true;
    else to += std::stoul(m[3].str());
  }
  if (!any || (w.from == 0 && open_end)) return std::nullopt;
  if (!open_end) w.to = to;
  return w;
}

std::string worst_trace_section(const json &w, const std::vector<std::string> &searched) {
  return trace_section(w, searched, "The worst counterexample (lowest top-level robustness)");
}

std::string trace_section(const json &w, const std::vector<std::string> &searched, const std::string &heading) {
  std::ostringstream os;
  const json &t = w.at("trace");
  const auto names = t.at("signals").get<std::vector<std::string>>();
  const auto rows = t.at("signal_values").get<std::vector<std::vector<double>>>();
  const auto predicates = w.at("predicates").get<std::vector<std::string>>();
  const std::vector<Comparison> compared = comparisons(predicates, names);
  const double dt = t.value("time_step", 0.0);
  const size_t last_row = rows.empty() ? 0 : rows.size() - 1;
  auto time = [&](size_t row) { return dt > 0 ? static_cast<double>(row) * dt : static_cast<double>(row); };
  os << "<h3>" << xml_escape(heading) << "</h3>\n";
  os << "<p class=\"sys\">" << xml_escape(w.at("label").get<std::string>()) << ", seed " << w.at("seed")
     << ", evaluation " << w.at("evaluation") << ": robustness <b>" << fixed_number(w.at("robustness").get<double>(), 4)
     << "</b> (replayed: " << fixed_number(w.at("replayed_robustness").get<double>(), 4) << "). Parameters: ";
  const auto order = parameter_order(t, searched);
  for (size_t i = 0; i < order.size(); ++i)
    os << (i ? ", " : "") << "<code>" << xml_escape(order[i]) << " = " << fixed_number(t.at("params").at(order[i]).get<double>(), 4)
       << "</code>";
  os << "</p>\n<div class=\"grid\">\n";
  // The input signals the search chose (a simulator with inputs publishes
  // them among its signals) get a chart of their own, after the outputs.
  std::vector<size_t> inputs;
  for (const auto &input : t.value("input_names", std::vector<std::string>())) {
    const auto at = std::find(names.begin(), names.end(), input);
    if (at != names.end()) inputs.push_back(static_cast<size_t>(at - names.begin()));
  }
  auto is_input = [&](size_t i) { return std::find(inputs.begin(), inputs.end(), i) != inputs.end(); };
  std::vector<size_t> shown;
  for (size_t i = 0; i < names.size(); ++i)
    if (!is_input(i) &&
        std::any_of(predicates.begin(), predicates.end(), [&](const std::string &p) { return mentions(p, names[i]); }))
      shown.push_back(i);
  if (shown.empty())
    for (size_t i = 0; i < names.size() && shown.size() < 4; ++i)
      if (!is_input(i)) shown.push_back(i);
  // Terminated before its step limit (a truncated episode ran its course).
  const bool ended_early = t.contains("terminated_at") && !t.at("terminated_at").is_null() && !t.value("truncated", false);
  size_t colour = 0;
  for (size_t i : shown) {
    LineChart chart(names[i], dt > 0 ? "time (s)" : "step", names[i], 370, 220);
    Series s;
    s.colour = palette(colour++);
    for (size_t k = 0; k < rows.size(); ++k) {
      s.x.push_back(time(k));
      s.y.push_back(rows[k].at(i));
    }
    chart.add(s);
    for (double th : thresholds(compared, i)) chart.add_rule({th, "threshold " + short_number(th), "#dc2626"});
    std::set<std::pair<size_t, size_t>> drawn;
    for (const auto &p : predicates) {
      const auto win = mentions(p, names[i]) ? predicate_window(p) : std::nullopt;
      if (!win) continue;
      const size_t to = win->to ? *win->to : std::max(last_row, win->from);
      if (!drawn.insert({win->from, to}).second) continue;
      chart.add_span({time(win->from), time(to), window_label(*win, dt, last_row), "#7c3aed"});
    }
    if (ended_early) {
      const size_t end = t.at("terminated_at").get<size_t>(), limit = t.value("step_limit", size_t{0});
      std::string label = "episode ended at step " + std::to_string(end);
      if (dt > 0) label += " (" + short_number(time(end)) + " s)";
      if (limit > end) label += " of " + std::to_string(limit);
      chart.add_marker({time(end), label, "#111827"});
      chart.include_x(time(limit));  // the steps it did not run
    }
    os << chart.svg();
  }
  if (!inputs.empty()) {
    os << "</div>\n<h4>Input signals</h4>\n<div class=\"grid\">\n";
    LineChart chart("input signals", dt > 0 ? "time (s)" : "step", "value", 370, 220);
    for (size_t i : inputs) {
      Series s;
      s.name = names[i];
      s.colour = palette(colour++);
      for (size_t k = 0; k < rows.size(); ++k) {
        s.x.push_back(time(k));
        s.y.push_back(rows[k].at(i));
      }
      chart.add(s);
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
