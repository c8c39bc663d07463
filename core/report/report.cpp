#include "report/report.hpp"

#include "analysis/efficacy.hpp"
#include "analysis/falsification_table.hpp"
#include "analysis/stats.hpp"
#include "report/confirmation_rates.hpp"
#include "report/counterexample_table.hpp"
#include "report/failures_html.hpp"
#include "report/pair_plot.hpp"
#include "report/progress_curves.hpp"
#include "report/report_script.hpp"
#include "report/requirement_summary.hpp"
#include "report/svg_plot.hpp"
#include "report/worst_trace_chart.hpp"
#include "campaign/counterexample_traces.hpp"
#include "common/errors.hpp"
#include "config/json_file.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace mfal::campaign {

using nlohmann::json;

namespace {

const char *kStyle = R"css(
body{font-family:-apple-system,"Segoe UI",Helvetica,Arial,sans-serif;margin:0;background:#f5f6f8;color:#1f2937}
header{background:#111827;color:#f9fafb;padding:22px 36px}
header h1{margin:0 0 6px 0;font-size:24px;font-weight:600}
header p{margin:0;color:#cbd5e1;font-size:14px}
main{padding:10px 36px 30px 36px;max-width:1240px}
section{background:#fff;border-radius:10px;box-shadow:0 1px 3px rgba(0,0,0,.08);padding:18px 24px;margin:22px 0}
h2{margin:0 0 8px 0;font-size:20px}
h3{font-size:15px;margin:18px 0 8px 0;color:#374151}
p.sys{margin:4px 0;font-size:13px;color:#4b5563}
code{background:#f3f4f6;padding:1px 5px;border-radius:4px;font-size:12px}
.cards{display:flex;flex-wrap:wrap;gap:12px;margin:14px 0}
.card{border:1px solid #e5e7eb;border-radius:8px;padding:10px 14px;min-width:190px}
.card .name{font-size:13px;font-weight:600}
.card .big{font-size:26px;font-weight:650}
.card .small{font-size:12px;color:#6b7280}
table{border-collapse:collapse;font-size:13px;margin:8px 0}
th,td{padding:5px 10px;border-bottom:1px solid #e5e7eb;text-align:right}
th{background:#f9fafb;font-weight:600}
td.l,th.l{text-align:left}
.swatch{display:inline-block;width:10px;height:10px;border-radius:2px;margin-right:6px}
.grid{display:flex;flex-wrap:wrap;gap:10px}
svg.chart{background:#fff}
svg .title{font-size:13px;font-weight:600;fill:#111827}
svg .tick{font-size:10px;fill:#6b7280}
svg .axis{font-size:11px;fill:#374151}
svg .legend{font-size:11px;fill:#111827}
svg .plot{fill:#fcfcfd;stroke:#d1d5db}
svg .grid{stroke:#eef0f3;stroke-width:1}
svg .line{fill:none;stroke-width:2}
svg .dashed{stroke-dasharray:5 3}
svg .band{opacity:.15;stroke:none}
svg .rule{stroke-width:1.2;stroke-dasharray:6 4}
svg .rulelabel,svg .windowlabel,svg .markerlabel{font-size:10px}
svg .window{opacity:.12;stroke:none}
svg .marker{stroke-width:1.5;stroke-dasharray:2 2}
svg .n0{fill:#fca5a5;stroke:#fca5a5}svg .n1{fill:#f87171;stroke:#f87171}svg .n2{fill:#dc2626;stroke:#dc2626}svg .n3{fill:#991b1b;stroke:#991b1b}
svg .p0{fill:#bfdbfe;stroke:#bfdbfe}svg .p1{fill:#93c5fd;stroke:#93c5fd}svg .p2{fill:#3b82f6;stroke:#3b82f6}svg .p3{fill:#1e3a8a;stroke:#1e3a8a}
svg .pt{fill-opacity:.85}
svg .low{fill:none;stroke-width:1.1}
svg .ring{fill:none;stroke:#111827;stroke-width:1.4}
svg .refuted{stroke:#111827;stroke-width:1.3}
p.note{font-size:12px;color:#6b7280;margin:6px 0}
.scroll{overflow-x:auto}
th.sort{cursor:pointer;user-select:none}
th[aria-sort=ascending]::after{content:" \25B2";font-size:9px}
th[aria-sort=descending]::after{content:" \25BC";font-size:9px}
button.more{margin:4px 0 8px 0;padding:4px 12px;border:1px solid #d1d5db;border-radius:6px;background:#f9fafb;cursor:pointer}
footer{font-size:12px;color:#6b7280;padding:0 36px 30px 36px;max-width:1180px}
)css";

// One method of one campaign, with its runs.
struct Group {
  std::string label;
  MethodKind method = MethodKind::mfbo;
  const CampaignRecord *record;
  std::vector<const RunRecord *> runs;
  std::string colour;
  json efficacy;               // method_efficacy over the runs, for the cards and the table
  bool regions_exact = false;  // some run's regions are the benchmark's known ones
};

// The method's name after a square of its colour (tables, cards).
std::string swatch_label(const Group &g) {
  return "<span class=\"swatch\" style=\"background:" + g.colour + "\"></span>" + xml_escape(g.label);
}

// Mean &#177; the half-width of its 95 % interval over seeds.
std::string fmt_ci(const MeanCi &m, int prec) {
  if (std::isnan(m.mean)) return "-";
  if (std::isnan(m.half)) return fixed_number(m.mean, prec);
  return fixed_number(m.mean, prec) + " &#177; " + fixed_number(m.half, prec);
}

Series series(const std::string &name, const std::string &colour, const MeanCurve &c, bool step) {
  Series s;
  s.name = name;
  s.colour = colour;
  s.x = c.x;
  s.y = c.mean;
  s.lo = c.lo;
  s.hi = c.hi;
  s.step = step;
  return s;
}

// Paper count after each search iteration (0 = after the initial design).
std::vector<double> count_by_iteration(const RunRecord &r, int iterations) {
  std::vector<double> out(static_cast<size_t>(iterations) + 1, 0.0);
  for (const auto &e : r.evaluations) {
    if (e.request.phase == Phase::confirm || !(e.result.robustness < 0.0)) continue;
    for (int k = e.request.phase == Phase::initial ? 0 : e.request.iteration; k <= iterations; ++k) out[static_cast<size_t>(k)] += 1;
  }
  // Past the last iteration a run that stopped early (cost budget) keeps its count.
  return out;
}

double total_cost(const RunRecord &r) {
  double c = 0;
  for (const auto &e : r.evaluations) c += e.result.cost;
  return c;
}

// A seeds × iterations strip coloured by the level each search iteration chose.
std::string level_strip(const Group &g, int iterations, const std::vector<std::string> &simulators) {
  const int cell = std::max(6, std::min(18, 560 / std::max(1, iterations)));
  const int rows = static_cast<int>(g.runs.size());
  const int ml = 60, mt = 30, w = std::max(ml + cell * iterations + 10, 480), h = mt + 12 * rows + 50;
  const uint32_t q = static_cast<uint32_t>(simulators.size());
  auto shade = [&](uint32_t level) {
    static const char *ramp[] = {"#bfdbfe", "#60a5fa", "#1d4ed8", "#1e3a8a"};
    if (q <= 1) return std::string(ramp[2]);
    const size_t i = static_cast<size_t>(std::lround(3.0 * level / (q - 1)));
    return std::string(level + 1 == q ? "#1e3a8a" : ramp[std::min<size_t>(i, 2)]);
  };
  std::ostringstream os;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\" width=\"" << w << "\" height=\"" << h
     << "\" viewBox=\"0 0 " << w << " " << h << "\">\n";
  os << "<text x=\"" << ml << "\" y=\"18\" class=\"title\">" << xml_escape(g.label)
     << ": level chosen at each iteration</text>\n";
  for (int r = 0; r < rows; ++r) {
    os << "<text x=\"" << ml - 6 << "\" y=\"" << mt + 12 * r + 9 << "\" class=\"tick\" text-anchor=\"end\">seed "
       << g.runs[static_cast<size_t>(r)]->seed << "</text>";
    for (const auto &e : g.runs[static_cast<size_t>(r)]->evaluations) {
      if (e.request.phase != Phase::search) continue;
      os << "<rect x=\"" << ml + cell * (e.request.iteration - 1) << "\" y=\"" << mt + 12 * r << "\" width=\""
         << cell - 1 << "\" height=\"11\" fill=\"" << shade(e.request.level) << "\"/>";
    }
    os << "\n";
  }
  const int ly = mt + 12 * rows + 8;
  for (int t : {1, iterations})
    os << "<text x=\"" << ml + cell * (t - 1) + cell / 2 << "\" y=\"" << ly + 6 << "\" class=\"tick\" text-anchor=\"middle\">"
       << t << "</text>";
  int lx = ml;
  for (uint32_t l = 0; l < q; ++l) {
    os << "<rect x=\"" << lx << "\" y=\"" << ly + 16 << "\" width=\"10\" height=\"10\" fill=\"" << shade(l) << "\"/>";
    const std::string name = "level " + std::to_string(l) + ": " + simulators[l];
    os << "<text x=\"" << lx + 14 << "\" y=\"" << ly + 25 << "\" class=\"legend\">" << xml_escape(name) << "</text>";
    lx += 24 + 7 * static_cast<int>(name.size());
  }
  os << "\n</svg>\n";
  return os.str();
}

std::string ci_html(const json &j, int prec) {
  if (j.at("mean").is_null()) return "-";
  std::string s = fixed_number(j.at("mean").get<double>(), prec);
  if (!j.at("ci95").is_null()) s += " &#177; " + fixed_number(j.at("ci95").get<double>(), prec);
  return s;
}

// Real failures per total cost, per method (core/analysis/efficacy.hpp).
std::string efficacy_html(const std::vector<Group> &groups) {
  std::ostringstream os;
  os << "<table>\n<tr><th class=\"l\">method</th><th>total cost</th>"
        "<th>found in</th><th>median cost to 1st confirmed</th><th>distinct confirmed</th>"
        "<th>confirmed / cost</th><th>regions found</th></tr>\n";
  bool exact = false;
  for (const auto &g : groups) {
    exact = exact || g.regions_exact;
    const json &e = g.efficacy;
    const json &f = e.at("first_confirmed");
    os << "<tr><td class=\"l\">" << swatch_label(g) << "</td><td>" << ci_html(e.at("total_cost"), 1) << "</td><td>" << f.at("found").get<size_t>()
       << " of " << f.at("runs").get<size_t>() << "</td><td>"
       << (f.at("median_cost").is_null() ? std::string("not reached") : fixed_number(f.at("median_cost").get<double>(), 1))
       << "</td><td>" << ci_html(e.at("confirmed"), 1) << "</td><td>" << ci_html(e.at("confirmed_per_cost"), 4)
       << "</td><td>" << ci_html(e.at("regions_found"), 2) << "</td></tr>\n";
  }
  os << "</table>\n<p class=\"note\">mean &#177; 95 % confidence interval (Student t) over seeds; total cost "
        "includes the confirmation runs. <b>found in</b>: runs with a confirmed (top-level) counterexample; the median "
        "cost to the first one is Kaplan&#8211;Meier's (runs without one censored at their total cost). "
        "<b>regions</b>: "
     << (exact ? "the benchmark's known failure regions (exact)"
               : "clusters of confirmed counterexamples (single linkage, 10 % of each parameter's range)")
     << ".</p>\n";
  return os.str();
}

// Per method: the real failures found (distinct confirmed counterexamples
// per seed), for what total cost, in how many regions, and the cost to the
// first one.
std::string failure_cards(const std::vector<Group> &groups) {
  std::ostringstream os;
  os << "<div class=\"cards\">\n";
  for (const auto &g : groups) {
    const json &e = g.efficacy;
    const json &f = e.at("first_confirmed");
    os << "<div class=\"card\"><div class=\"name\">" << swatch_label(g) << "</div><div class=\"big\">"
       << fixed_number(e.at("confirmed").at("mean").get<double>(), 1)
       << "</div><div class=\"small\">real failures per seed (distinct confirmed counterexamples)<br/>for a total cost of "
       << ci_html(e.at("total_cost"), 1) << "; regions " << ci_html(e.at("regions_found"), 1) << "<br/>first one: "
       << (f.at("median_cost").is_null() ? std::string("not reached by half the seeds")
                                         : "median cost " + fixed_number(f.at("median_cost").get<double>(), 1))
       << " (found in " << f.at("found").get<size_t>() << " of " << f.at("runs").get<size_t>() << " seeds)</div></div>\n";
  }
  os << "</div>\n";
  return os.str();
}

// How far each lower level's counterexamples held on the top level.
std::string confirmation_html(const std::vector<Group> &groups) {
  std::ostringstream os;
  for (const auto &g : groups) {
    if (g.record->system.simulators.size() < 2) continue;
    for (const LevelJudgement &j : confirmation_rates(g.runs, *g.record)) {
      if (j.found == 0) continue;
      if (os.tellp() == 0)
        os << "<h3>Lower-level counterexamples, judged on the top level</h3>\n<table class=\"judgement\">\n"
              "<tr><th class=\"l\">method</th><th class=\"l\">level</th><th>found</th><th>confirmed</th>"
              "<th>refuted</th><th>confirmed rate</th><th>duplicate</th><th>not run on the top level</th></tr>\n";
      const Interval ci = j.confirmed_rate95();
      os << "<tr><td class=\"l\">" << swatch_label(g) << "</td><td class=\"l\">" << j.level << ": <code>"
         << xml_escape(g.record->system.simulators[j.level]) << "</code></td><td>" << j.found << "</td><td>"
         << j.confirmed << "</td><td>" << j.refuted << "</td><td>";
      if (std::isnan(j.confirmed_rate())) os << "-";
      else
        os << fixed_number(100 * j.confirmed_rate(), 0) << " % [" << fixed_number(100 * ci.lo, 0) << ", "
           << fixed_number(100 * ci.hi, 0) << "]";
      os << "</td><td>" << j.duplicate << "</td><td>" << j.unconfirmed << "</td></tr>\n";
    }
  }
  if (os.tellp() == 0) return "";
  os << "</table>\n<p class=\"note\">Counterexamples a lower level found (robustness &lt; 0 there), all seeds "
        "together. <b>confirmed</b> / <b>refuted</b>: its confirmation run on the top level failed / did not; the "
        "confirmed rate is confirmed / (confirmed + refuted) with its 95 % Wilson interval. <b>duplicate</b>: within "
        "the distinct tolerance of one already run there. The refuted ones are the crosses in the parameter-space "
        "view.</p>\n";
  return os.str();
}

// Counts and costs per method: what the paper reports beside the real failures.
std::string counts_table(const std::vector<Group> &groups) {
  std::ostringstream os;
  os << "<h3>Counts and costs</h3>\n<table>\n<tr><th class=\"l\">method</th><th>seeds</th><th>paper count</th>"
        "<th>confirmed</th><th>top-level evals</th><th>search cost</th><th>confirmation cost</th>"
        "<th>min top-level robustness</th></tr>\n";
  for (const auto &g : groups) {
    std::vector<double> paper, conf, top, cost, ccost, rho;
    for (const RunRecord *r : g.runs) {
      const json s = run_summary(*r, *g.record);
      paper.push_back(s.at("paper_count"));
      conf.push_back(s.at("confirmed"));
      top.push_back(s.at("top_level_evaluations"));
      cost.push_back(s.at("cost"));
      ccost.push_back(s.at("confirmation").at("cost"));
      if (!s.at("min_top_robustness").is_null()) rho.push_back(s.at("min_top_robustness"));
    }
    os << "<tr><td class=\"l\">" << swatch_label(g) << "</td><td>" << g.runs.size() << "</td><td>" << fmt_ci(mean_ci(paper), 1) << "</td><td>"
       << fmt_ci(mean_ci(conf), 1) << "</td><td>" << fmt_ci(mean_ci(top), 1) << "</td><td>" << fmt_ci(mean_ci(cost), 1)
       << "</td><td>" << fmt_ci(mean_ci(ccost), 1) << "</td><td>" << fmt_ci(mean_ci(rho), 3) << "</td></tr>\n";
  }
  os << "</table>\n<p class=\"note\">mean &#177; 95 % confidence interval (Student t) over seeds. <b>paper "
        "count</b>: evaluations (initial design and search, any level) with robustness &lt; 0, as the paper counts; "
        "<b>confirmed</b>: distinct top-level counterexamples (found on the top level or confirmed there).</p>\n";
  return os.str();
}

// The section of requirement `number`; its anchor is the section's id, when a summary above links to it.
std::string experiment_section(const Requirement &requirement, size_t number, Episodes &episodes) {
  const std::vector<const ReportInput *> &inputs = requirement.campaigns;
  const std::string &anchor = requirement.anchor;
  std::vector<Group> groups;
  for (const ReportInput *in : inputs)
    for (const auto &m : in->record.campaign.methods) {
      Group g{m.label, m.kind, &in->record, {}, palette(groups.size()), json(), false};
      for (const auto &r : in->record.runs)
        if (r.label == m.label) g.runs.push_back(&r);
      if (g.runs.empty()) continue;
      std::vector<RunEfficacy> runs;
      for (const RunRecord *r : g.runs) {
        runs.push_back(run_efficacy(*r, *g.record));
        g.regions_exact = g.regions_exact || runs.back().regions_exact;
      }
      g.efficacy = method_efficacy(runs);
      groups.push_back(std::move(g));
    }
  const CampaignRecord &first = inputs.front()->record;
  std::ostringstream os;
  os << (anchor.empty() ? std::string("<section>") : "<section id=\"" + anchor + "\">") << "\n<h2>"
     << xml_escape(requirement.name) << "</h2>\n";
  for (const ReportInput *in : inputs) {
    const auto &rec = in->record;
    os << "<p class=\"sys\"><b>" << xml_escape(rec.campaign.name) << "</b>";
    if (!rec.campaign.description.empty()) os << " &#8212; " << xml_escape(rec.campaign.description);
    os << "<br/>levels (lowest first): ";
    for (size_t l = 0; l < rec.system.simulators.size(); ++l)
    {
      os << (l ? " &#8594; " : "") << "<code>" << xml_escape(rec.system.simulators[l]) << "</code> (cost "
         << short_number(rec.system.costs[l]);
      const json &cal = rec.system.calibration;  // measured costs: the figure against the declared one
      if (cal.is_object() && l < cal.at("levels").size() && cal.at("levels").at(l).value("measured", false))
        os << ", measured: " << short_number(cal.at("levels").at(l).at("seconds").get<double>() * 1e3)
           << " ms per evaluation; declared " << short_number(cal.at("levels").at(l).at("declared").get<double>());
      os << ")";
    }
    os << "; " << rec.campaign.seeds.size() << " seed(s); " << rec.campaign.budget.iterations << " iterations</p>\n";
  }
  os << "<p class=\"sys\">specification: <code>" << xml_escape(first.system.formula) << "</code><br/>searched: ";
  for (size_t i = 0; i < first.system.param_names.size(); ++i)
    os << (i ? ", " : "") << "<code>" << xml_escape(first.system.param_names[i]) << " &#8712; ["
       << short_number(first.system.lower[i]) << ", " << short_number(first.system.upper[i]) << "]</code>";
  os << "</p>\n";

  std::vector<const CampaignRecord *> records;
  for (const ReportInput *in : inputs) records.push_back(&in->record);

  // The answer first: the real failures found, then where they are.
  os << "<div class=\"failures-found\">\n<h3>Real failures found</h3>\n" << failure_cards(groups)
     << efficacy_html(groups) << "</div>\n";
  os << "<div class=\"where\">\n" << parameter_space_view(records) << "</div>\n";
  os << violated_predicates_table(records) << confirmation_html(groups);

  // Progress over cost.
  int iterations = 0;
  double max_cost = 0;
  for (const auto &g : groups) {
    iterations = std::max(iterations, g.record->campaign.budget.iterations);
    for (const RunRecord *r : g.runs) max_cost = std::max(max_cost, total_cost(*r));
  }
  std::vector<double> it_grid, cost_grid;
  for (int k = 0; k <= iterations; ++k) it_grid.push_back(k);
  for (int k = 0; k <= 80; ++k) cost_grid.push_back(max_cost * k / 80.0);
  LineChart conf_c("Distinct confirmed counterexamples vs total cost", "total cost (confirmations included)",
                   "distinct confirmed", 520, 300);
  LineChart rho_c("Minimum top-level robustness vs total cost", "total cost (confirmations included)", "min robustness",
                  520, 300);
  LineChart by_c("Counterexamples found vs total cost (paper count)", "total cost (confirmations included)",
                 "counterexamples", 520, 300);
  LineChart by_it("Counterexamples found vs iteration (paper count)", "search iteration (0 = after the initial design)",
                  "counterexamples", 520, 300);
  conf_c.include_y(0);
  by_it.include_y(0);
  by_c.include_y(0);
  rho_c.add_rule({0.0, "falsified below", "#6b7280"});
  for (const auto &g : groups) {
    std::vector<std::vector<double>> it_runs, c_runs, rho_runs, conf_runs;
    const uint32_t top = static_cast<uint32_t>(g.record->system.costs.size() - 1);
    for (const RunRecord *r : g.runs) {
      it_runs.push_back(count_by_iteration(*r, iterations));
      const RunCostCurves c = cost_curves(*r, top, cost_grid);
      c_runs.push_back(c.paper_count);
      rho_runs.push_back(c.min_top_robustness);
      conf_runs.push_back(confirmed_by_cost(*r, *g.record, cost_grid));
    }
    conf_c.add(series(g.label, g.colour, mean_curve(cost_grid, conf_runs), true));
    rho_c.add(series(g.label, g.colour, mean_curve(cost_grid, rho_runs), true));
    by_c.add(series(g.label, g.colour, mean_curve(cost_grid, c_runs), true));
    by_it.add(series(g.label, g.colour, mean_curve(it_grid, it_runs), true));
  }
  os << "<h3>Progress over total cost</h3>\n<div class=\"grid\">\n" << conf_c.svg() << rho_c.svg() << by_c.svg()
     << by_it.svg() << "</div>\n<p class=\"note\">Every chart: the mean over seeds (line) and its 95 % confidence "
        "interval (band, Student t; none for one seed). A seed that has spent its budget keeps its last value at every "
        "larger cost, so the mean moves only by what the seeds find. The minimum robustness is drawn from the cost at "
        "which every seed has run the top level. <b>paper count</b>: evaluations (initial design and search, any "
        "level) with robustness &lt; 0, as the paper counts.</p>\n";
  bool strips = false;
  for (const auto &g : groups)
    if (g.method == MethodKind::mfbo && g.record->system.simulators.size() > 1) {
      if (!strips) os << "<h3>Fidelity level chosen by MF-BO</h3>\n<div class=\"grid\">\n";
      strips = true;
      os << level_strip(g, iterations, g.record->system.simulators);
    }
  if (strips) os << "</div>\n";

  // The worst counterexample across the experiment's campaigns.
  const ReportInput *worst = lowest_worst_trace(inputs, "trace");
  if (worst)
    os << worst_trace_section(worst->worst_trace, episodes.worst_of(*worst), worst->record.system.param_names);
  for (const ReportInput *in : inputs)
    if (in->worst_trace.is_object() && in->worst_trace.contains("replay_failure"))
      os << "<p class=\"note\">" << xml_escape(in->record.campaign.name) << ": "
         << xml_escape(replay_failure_line(in->worst_trace)) << ".</p>\n";

  std::vector<const json *> traces;
  for (const ReportInput *in : inputs) traces.push_back(&in->counterexample_traces);
  os << counts_table(groups) << failures_html(records) << counterexample_table(records, traces, "e" + std::to_string(number)) << "</section>\n";
  return os.str();
}

}  // namespace

const ReportInput *lowest_worst_trace(const std::vector<const ReportInput *> &inputs, const char *key) {
  const ReportInput *worst = nullptr;
  for (const ReportInput *in : inputs)
    if (in->worst_trace.is_object() && in->worst_trace.contains(key) &&
        (!worst || in->worst_trace.at("robustness").get<double>() < worst->worst_trace.at("robustness").get<double>()))
      worst = in;
  return worst;
}

std::string render_report(const std::vector<ReportInput> &inputs) {
  // Campaigns that search input signals (the falsification competitions'
  // problems) lead with each requirement's table row and best falsifying
  // input, linked to its section.
  const bool summary = searches_inputs(inputs);
  // One section per requirement (a campaign's experiment), grouped as its table rows are.
  std::vector<const CampaignRecord *> records;
  for (const auto &in : inputs) records.push_back(&in.record);
  std::vector<Requirement> requirements;
  for (const RequirementGroup &g : group_by_requirement(records)) {
    Requirement r{g.name, summary ? "experiment-" + std::to_string(requirements.size()) : std::string(), {}};
    for (size_t i : g.members) r.campaigns.push_back(&inputs[i]);
    requirements.push_back(std::move(r));
  }
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n"
     << "<title>mfal falsification report</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
  size_t runs = 0;
  for (const auto &in : inputs) runs += in.record.runs.size();
  os << "<header><h1>Falsification report</h1><p>" << requirements.size() << " experiment(s), " << inputs.size()
     << " campaign(s), " << runs
     << " run(s). A counterexample is an environment configuration whose closed-loop trajectory violates the "
        "specification (robustness &lt; 0).</p></header>\n<main>\n";
  Episodes episodes;  // a worst trace the summary and its section both draw is read once
  if (summary) os << requirement_summary(requirements, episodes);
  for (size_t i = 0; i < requirements.size(); ++i) os << experiment_section(requirements[i], i, episodes);
  os << "</main>\n<footer>Generated by mfal from the run journals. Confirmation runs re-evaluate lower-level "
        "counterexamples on the top level; they are costed separately in the tables and included in the cost axes.</footer>\n"
     << "<script>" << report_script() << "</script>\n</body>\n</html>\n";
  return os.str();
}

std::vector<ReportInput> load_report_inputs(const std::filesystem::path &dir) {
  auto load_one = [](const std::filesystem::path &d) {
    ReportInput in{load_results(d), json(), json()};
    if (std::filesystem::exists(d / "worst_trace.json")) in.worst_trace = config::load_json_file(d / "worst_trace.json");
    if (std::filesystem::exists(d / "counterexample_traces.json"))
      in.counterexample_traces = config::load_json_file(d / "counterexample_traces.json");
    return in;
  };
  std::vector<ReportInput> out;
  if (std::filesystem::exists(dir / "campaign.json")) {
    out.push_back(load_one(dir));
    return out;
  }
  if (!std::filesystem::is_directory(dir)) throw InputError(dir.string() + ": no such results folder");
  std::vector<std::filesystem::path> subs;
  for (const auto &entry : std::filesystem::directory_iterator(dir))
    if (entry.is_directory() && std::filesystem::exists(entry.path() / "campaign.json")) subs.push_back(entry.path());
  std::sort(subs.begin(), subs.end());
  if (subs.empty())
    throw InputError(dir.string() + ": not a results folder (no campaign.json here or in its subfolders)");
  for (const auto &s : subs) out.push_back(load_one(s));
  return out;
}

void write_report(const std::filesystem::path &dir, const std::filesystem::path &file) {
  write_file_atomic(file, render_report(load_report_inputs(dir)));
}

}  // namespace mfal::campaign
