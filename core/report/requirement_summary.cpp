#include "report/requirement_summary.hpp"

#include "analysis/falsification_table.hpp"
#include "campaign/counterexample_traces.hpp"
#include "report/svg_plot.hpp"

#include <algorithm>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

namespace mfal::campaign {

using nlohmann::json;

namespace {

std::string optional_number(const std::optional<double> &v) { return v ? fixed_number(*v, 1) : "&#8211;"; }

// The op as plain text for an SVG label (the chart escapes it).
std::string op_text(const std::string &op) {
  if (op == "<=") return "\u2264";
  if (op == ">=") return "\u2265";
  return op;
}

std::string table_html(const std::vector<Requirement> &requirements) {
  std::ostringstream os;
  os << "<table class=\"falsification\">\n<tr><th class=\"l\">requirement</th><th class=\"l\">method</th><th>FR</th>"
        "<th>mean sims</th><th>median sims</th><th>mean cost</th><th>median cost</th></tr>\n";
  for (const auto &r : requirements) {
    std::vector<const CampaignRecord *> campaigns;
    for (const ReportInput *in : r.campaigns) campaigns.push_back(&in->record);
    bool first = true;
    for (const auto &row : falsification_rows(r.name, campaigns)) {
      const MethodFalsification &f = row.figures;
      os << "<tr data-requirement=\"" << xml_escape(row.requirement) << "\"><td class=\"l\">";
      if (first) os << "<a href=\"#" << r.anchor << "\">" << xml_escape(row.requirement) << "</a>";
      os << "</td><td class=\"l\">" << xml_escape(row.method) << "</td><td>" << f.falsified << "/" << f.runs << "</td><td>"
         << optional_number(f.mean_simulations) << "</td><td>" << optional_number(f.median_simulations) << "</td><td>"
         << (row.uses_levels ? optional_number(f.mean_cost) : "") << "</td><td>"
         << (row.uses_levels ? optional_number(f.median_cost) : "") << "</td></tr>\n";
      first = false;
    }
  }
  os << "</table>\n<p class=\"note\"><b>FR</b>: runs with a top-level violation (robustness &lt; 0) out of all runs; "
        "<b>sims</b>: top-level simulations up to and including the first violation, mean and median over the runs "
        "with one (the competition's convention); <b>cost</b>: the total cost to it (every level and confirmation run) "
        "in top-level simulations, for the methods that use the cheap levels.</p>\n";
  return os.str();
}

std::string requirement_html(const Requirement &r, Episodes &episodes) {
  size_t runs = 0, methods = 0;
  for (const ReportInput *in : r.campaigns) {
    runs += in->record.runs.size();
    methods += in->record.campaign.methods.size();
  }
  const ReportInput *campaign = lowest_worst_trace(r.campaigns, "robustness");
  const json *worst = campaign ? &campaign->worst_trace : nullptr;
  const bool violated = worst && worst->at("robustness").get<double>() < 0;
  std::ostringstream os;
  os << "<div class=\"requirement\" data-requirement=\"" << xml_escape(r.name) << "\" data-violated=\""
     << (violated ? "true" : "false") << "\">\n<h3><a href=\"#" << r.anchor << "\">" << xml_escape(r.name) << "</a>: "
     << (violated ? "falsified" : "no violation") << "</h3>\n";
  const std::string of = std::to_string(runs) + " run(s) of " + std::to_string(methods) + " method(s)";
  if (!worst) {
    os << "<p class=\"sys\">No top-level evaluation succeeded in " << of << ": nothing to draw.</p>\n</div>\n";
    return os.str();
  }
  const std::string who = "<b>" + xml_escape(worst->at("label").get<std::string>()) + "</b>, seed <b>" +
                          worst->at("seed").dump() + "</b> (evaluation " + worst->at("evaluation").dump() +
                          " of campaign <code>" + xml_escape(campaign->record.campaign.name) + "</code>)";
  const std::string rho = fixed_number(worst->at("robustness").get<double>(), 4);
  if (!violated) {
    os << "<p class=\"sys\">No violation in " << of << ": the lowest top-level robustness is <b>" << rho
       << "</b>, found by " << who << ".</p>\n";
  } else {
    os << "<p class=\"sys\">Best falsifying input: the lowest top-level robustness over " << of << ", <b>" << rho
       << "</b>, found by " << who << ".";
    if (worst->contains("replayed_robustness"))
      os << " Replayed: " << fixed_number(worst->at("replayed_robustness").get<double>(), 4) << ".";
    os << "</p>\n";
  }
  const json &params = worst->contains("trace") ? worst->at("trace").at("params") : json();
  if (violated && campaign->record.campaign.inputs.empty() && params.is_object()) {
    os << "<p class=\"sys\">parameters: ";
    bool first = true;
    for (const auto &n : campaign->record.system.param_names)
      if (params.contains(n)) {
        os << (first ? "" : ", ") << "<code>" << xml_escape(n) << " = " << fixed_number(params.at(n).get<double>(), 4) << "</code>";
        first = false;
      }
    os << "</p>\n";
  }
  os << "<p class=\"sys\">specification: <code>" << xml_escape(worst->at("formula").get<std::string>()) << "</code></p>\n";
  if (violated) {
    if (worst->contains("trace")) os << falsifying_input_charts(episodes.worst_of(*campaign));
    else os << "<p class=\"note\">" << xml_escape(replay_failure_line(*worst)) << ".</p>\n";
  }
  os << "</div>\n";
  return os.str();
}

// The last row any predicate can read: the sum of every temporal
// operator's upper bound in it (nested ones add; side by side ones reach
// less than their sum). Nothing when one is unbounded.
std::optional<size_t> rows_read(const std::vector<std::string> &predicates) {
  static const std::regex op(R"(\b(always|eventually|until)\b(\[([0-9]+),([0-9]+|inf)\])?)");
  size_t most = 0;
  for (const auto &p : predicates) {
    size_t sum = 0;
    for (auto it = std::sregex_iterator(p.begin(), p.end(), op); it != std::sregex_iterator(); ++it) {
      if (!(*it)[2].matched || (*it)[4].str() == "inf") return std::nullopt;
      sum += std::stoul((*it)[4].str());
    }
    most = std::max(most, sum);
  }
  return most;
}

}  // namespace

bool searches_inputs(const std::vector<ReportInput> &inputs) {
  return std::any_of(inputs.begin(), inputs.end(), [](const ReportInput &in) { return !in.record.campaign.inputs.empty(); });
}

std::string falsifying_input_charts(const Episode &e) {
  const auto &names = e.names;
  const auto &predicates = e.predicates;
  const size_t last_row = e.last_row();
  // Drawn as far as the specification reads (NNx reads 3 s of a 40 s run).
  const auto read = rows_read(predicates);
  const bool cut = read && *read > 0 && *read < last_row;
  const size_t drawn = cut ? *read + 1 : e.rows.size();
  std::vector<double> time;
  for (size_t k = 0; k < drawn; ++k) time.push_back(e.time(k));
  // f(row) over the drawn rows.
  auto over_rows = [&](const auto &f) {
    std::vector<double> y;
    for (size_t k = 0; k < drawn; ++k) y.push_back(f(e.rows[k]));
    return y;
  };
  auto column = [&](size_t i) { return over_rows([&](const std::vector<double> &row) { return i < row.size() ? row[i] : 0.0; }); };

  // What each distinct expression is compared with, in text order.
  std::vector<std::pair<std::string, std::vector<Comparison>>> compared;
  for (const auto &c : e.compared) {
    auto at = std::find_if(compared.begin(), compared.end(), [&](const auto &x) { return x.first == c.read.text(); });
    if (at == compared.end()) compared.push_back({c.read.text(), {c}});
    else at->second.push_back(c);
  }
  auto chart_of = [&](const std::string &title, const std::vector<double> &y, const std::vector<Comparison> &against,
                      size_t colour) {
    LineChart chart(title, e.x_label(), title, 370, 220);
    Series s;
    s.colour = palette(colour < 1 ? colour : colour + 1);  // red (palette 1) marks the thresholds
    s.x = time;
    s.y = y;
    chart.add(s);
    std::set<std::string> bounds;
    std::vector<size_t> windows;
    for (const auto &c : against) {
      if (c.bound.constant()) {
        const double v = c.bound.value({});
        if (bounds.insert("=" + short_number(v)).second)
          chart.add_rule({v, "threshold " + op_text(c.op) + " " + short_number(v), "#dc2626"});
      } else if (bounds.insert(c.bound.text()).second) {
        Series b;
        b.name = "bound: " + c.bound.text();
        b.colour = "#dc2626";
        b.dashed = true;
        b.x = time;
        b.y = over_rows([&](const std::vector<double> &row) { return c.bound.value(row); });
        chart.add(b);
      }
      windows.push_back(c.predicate);
    }
    shade_windows(chart, e, windows);
    return chart.svg();
  };

  std::ostringstream os;
  os << "<div class=\"grid falsifying\">\n";
  size_t colour = 0;
  std::set<std::string> inputs;
  for (size_t i : e.input_columns()) {
    const std::string &input = names[i];
    std::vector<Comparison> against;
    for (const auto &[text, cs] : compared)
      if (text == input) against = cs;
    inputs.insert(input);
    os << "<div class=\"input\">" << chart_of("input: " + input, column(i), against, colour++) << "</div>\n";
  }
  for (const auto &[text, cs] : compared) {
    if (inputs.count(text)) continue;
    const Expression &compared_side = cs.front().read;
    os << "<div class=\"output\">"
       << chart_of(text, over_rows([&](const std::vector<double> &row) { return compared_side.value(row); }), cs, colour++)
       << "</div>\n";
  }
  bool none_read = compared.empty();
  if (none_read)  // nothing the report could read: the signals the predicates name, without thresholds
    for (size_t i : e.mentioned_outputs())
      os << "<div class=\"output\">" << chart_of(names[i], column(i), {}, colour++) << "</div>\n";
  os << "</div>\n<p class=\"note\">";
  if (!e.input_names.empty()) os << "The input signals the search chose (first), then ";
  else os << "No input signals (the searched parameters are in the requirement's section); ";
  os << "what the specification's predicates compare, over time. Dashed red: the threshold or bound each is compared "
        "with, read from the specification's text";
  if (none_read) os << " (none could be read from it: the signals its predicates name are drawn without one; the "
                       "robustness and the formula above are the requirement)";
  os << ". Shaded: the rows a bounded temporal operator reads (in steps).";
  if (cut)
    os << " Drawn to row " << *read << (e.dt > 0 ? " (" + short_number(e.time(*read)) + " s)" : "")
       << " of " << last_row << ": the specification reads no further.";
  os << "</p>\n";
  return os.str();
}

std::string requirement_summary(const std::vector<Requirement> &requirements, Episodes &episodes) {
  std::ostringstream os;
  os << "<section class=\"requirements\">\n<h2>Per requirement: falsification and the best falsifying input</h2>\n"
     << table_html(requirements);
  for (const auto &r : requirements) os << requirement_html(r, episodes);
  os << "</section>\n";
  return os.str();
}

}  // namespace mfal::campaign
