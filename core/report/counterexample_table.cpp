#include "report/counterexample_table.hpp"

#include "campaign/counterexample_traces.hpp"
#include "report/svg_plot.hpp"
#include "report/worst_trace_chart.hpp"

#include <algorithm>
#include <map>
#include <cmath>
#include <numeric>
#include <sstream>

namespace mfal::campaign {

namespace {

// The top-level evaluation that decides a counterexample: itself on the top
// level, else its confirmation.
const Evaluation *top_evaluation(const RunRecord &run, const Counterexample &c) {
  const size_t i = c.confirmation ? *c.confirmation : c.index;
  if (i < run.evaluations.size() && run.evaluations[i].index == i) return &run.evaluations[i];
  for (const auto &e : run.evaluations)
    if (e.index == i) return &e;
  return nullptr;
}

std::string predicate_name(size_t k) { return "P" + std::to_string(k + 1); }

// Every distinct confirmed counterexample with its id in counterexamples.json
// and its deciding top-level evaluation.
struct Row {
  size_t campaign;  // index into the records
  const CampaignRecord *record;
  const RunRecord *run;
  Counterexample c;
  size_t id;
  const Evaluation *top;
};
std::vector<Row> confirmed_rows(const std::vector<const CampaignRecord *> &records) {
  std::vector<Row> rows;
  for (size_t k = 0; k < records.size(); ++k) {
    const CampaignRecord *rec = records[k];
    size_t id = 0;
    for (const auto &r : rec->runs)
      for (const auto &c : counterexamples(r, *rec)) {
        const size_t this_id = id++;
        if (c.distinct_top) rows.push_back({k, rec, &r, c, this_id, top_evaluation(r, c)});
      }
  }
  return rows;
}

}  // namespace

std::vector<size_t> violated_predicates(const Evaluation &top_level) {
  const auto &p = top_level.result.predicates;
  std::vector<size_t> out;
  for (size_t k = 0; k < p.size(); ++k)
    if (p[k] < 0.0) out.push_back(k);
  std::stable_sort(out.begin(), out.end(), [&](size_t a, size_t b) { return p[a] < p[b]; });
  return out;
}

std::string counterexample_table(const std::vector<const CampaignRecord *> &records,
                                 const std::vector<const nlohmann::json *> &traces, const std::string &id_prefix) {
  const std::vector<Row> rows = confirmed_rows(records);
  if (rows.empty()) return "";
  // The replayed episode of each counterexample, by (campaign, id).
  std::map<std::pair<size_t, size_t>, const nlohmann::json *> episode;
  for (size_t k = 0; k < traces.size() && k < records.size(); ++k)
    if (traces[k] && traces[k]->is_array())
      for (const auto &t : *traces[k])
        if (t.contains("counterexample")) episode[{k, t.at("counterexample").get<size_t>()}] = &t;
  auto trace_id = [&](const Row &row) { return id_prefix + "-c" + std::to_string(row.campaign) + "-" + std::to_string(row.id); };
  const CampaignRecord &first = *records.front();
  const bool predicates = first.system.predicate_texts.size() > 1;
  std::ostringstream os;
  os << "<div class=\"counterexample-block\">\n<h3>Confirmed counterexamples</h3>\n<div class=\"scroll\">\n"
     << "<table class=\"sortable counterexamples\" data-shown=\"" << kShownRows << "\">\n<thead><tr>"
     << "<th class=\"l\">campaign</th><th class=\"l\">method</th><th>seed</th>";
  for (const auto &p : first.system.param_names) os << "<th>" << xml_escape(p) << "</th>";
  os << "<th>level</th><th>robustness</th><th>top-level robustness</th>";
  if (predicates) os << "<th class=\"l\">violated predicates</th>";
  os << "<th class=\"l\">status</th><th class=\"l\">replay</th></tr></thead>\n<tbody>\n";
  for (const Row &row : rows) {
    const Counterexample &c = row.c;
    os << "<tr><td class=\"l\">" << xml_escape(row.record->campaign.name) << "</td><td class=\"l\">"
       << xml_escape(row.run->label) << "</td><td>" << row.run->seed << "</td>";
    for (double v : c.x) os << "<td>" << fixed_number(v, 4) << "</td>";
    os << "<td>" << c.level << "</td><td>" << fixed_number(c.robustness, 4) << "</td><td>"
       << (c.top_robustness ? fixed_number(*c.top_robustness, 4) : "-") << "</td>";
    if (predicates) {
      os << "<td class=\"l\">";
      if (row.top) {
        const auto v = violated_predicates(*row.top);
        for (size_t k = 0; k < v.size(); ++k) os << (k ? ", " : "") << predicate_name(v[k]);
      }
      os << "</td>";
    }
    os << "<td class=\"l\">" << to_string(c.status) << "</td><td class=\"l\">";
    if (const auto it = episode.find({row.campaign, row.id}); it != episode.end()) {
      if (it->second->contains("trace"))
        os << "<button type=\"button\" class=\"trace\" data-trace=\"" << trace_id(row) << "\">signals</button> ";
      else
        os << "<span class=\"replay-failed\">replay failed: "
           << xml_escape(it->second->at("replay_failure").at("reason").get<std::string>() + ": " +
                         it->second->at("replay_failure").at("message").get<std::string>())
           << "</span> ";
    }
    os << "<code>mfal replay DIR --counterexample " << row.id << "</code></td></tr>\n";
  }
  os << "</tbody>\n</table>\n</div>\n<p class=\"note\">" << rows.size()
     << " distinct confirmed counterexamples; click a column's heading to sort by it, <b>signals</b> to see a "
        "counterexample's episode (replayed on the top level after the runs, the first "
     << kTracedCounterexamples << " of each campaign) below the table. DIR is the campaign's results folder; "
        "<code>mfal replay</code> runs a counterexample again.";
  if (predicates) os << " Violated predicates: those below 0 on the top level, most violated first.";
  os << "</p>\n<div class=\"trace-view\"></div>\n";
  for (const Row &row : rows) {
    const auto it = episode.find({row.campaign, row.id});
    if (it == episode.end() || !it->second->contains("trace")) continue;
    os << "<template id=\"" << trace_id(row) << "\">"
       << trace_section(*it->second, row.record->system.param_names,
                        "Counterexample " + std::to_string(row.id) + " of " + row.record->campaign.name + ": " +
                            row.run->label + ", seed " + std::to_string(row.run->seed))
       << "</template>\n";
  }
  os << "</div>\n";
  return os.str();
}

std::string violated_predicates_table(const std::vector<const CampaignRecord *> &records) {
  const CampaignRecord &first = *records.front();
  const auto &texts = first.system.predicate_texts;
  if (texts.size() < 2) return "";
  const std::vector<Row> rows = confirmed_rows(records);
  std::vector<size_t> count(texts.size(), 0), most(texts.size(), 0);
  std::vector<double> lowest(texts.size(), NAN);
  size_t judged = 0;
  for (const Row &row : rows) {
    if (!row.top || row.top->result.predicates.size() != texts.size() || row.record->system.predicate_texts != texts)
      continue;
    ++judged;
    const auto v = violated_predicates(*row.top);
    if (!v.empty()) ++most[v.front()];
    for (size_t k : v) {
      ++count[k];
      const double p = row.top->result.predicates[k];
      if (std::isnan(lowest[k]) || p < lowest[k]) lowest[k] = p;
    }
  }
  if (judged == 0) return "";
  std::ostringstream os;
  os << "<h3>Which predicate failed</h3>\n<table class=\"predicates\">\n<tr><th class=\"l\"></th>"
        "<th class=\"l\">predicate</th><th>violated by</th><th>most violated in</th><th>lowest robustness</th></tr>\n";
  for (size_t k = 0; k < texts.size(); ++k)
    os << "<tr><td class=\"l\">" << predicate_name(k) << "</td><td class=\"l\"><code>" << xml_escape(texts[k])
       << "</code></td><td>" << count[k] << " of " << judged << "</td><td>" << most[k] << "</td><td>"
       << fixed_number(lowest[k], 4) << "</td></tr>\n";
  os << "</table>\n<p class=\"note\">Over the distinct confirmed counterexamples, on the top level: how many "
        "violate each predicate of the specification (robustness &lt; 0), and for how many it is the most violated "
        "one. The specification combines them as <code>"
     << xml_escape(first.system.formula) << "</code>.</p>\n";
  return os.str();
}

}  // namespace mfal::campaign
