#include "analysis/efficacy.hpp"
#include "analysis/falsification_table.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

namespace mfal::campaign {

using nlohmann::json;

namespace {

EngineConfig distinct_config(const CampaignRecord &rec) {
  EngineConfig e;
  e.lower = rec.system.lower;
  e.upper = rec.system.upper;
  e.costs = rec.system.costs;
  e.distinct_tolerance = rec.campaign.distinct_tolerance;
  e.prefix_levels = rec.system.prefix_levels;
  return e;
}

// Single-linkage clusters of `points` (see kClusterLink): union–find.
int clusters(const std::vector<std::vector<double>> &points, const CampaignRecord &rec) {
  std::vector<size_t> parent(points.size());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (size_t i = 0; i < points.size(); ++i)
    for (size_t j = 0; j < i; ++j) {
      bool near = true;
      for (size_t k = 0; k < points[i].size() && near; ++k)
        near = std::abs(points[i][k] - points[j][k]) <= kClusterLink * (rec.system.upper[k] - rec.system.lower[k]);
      if (near) parent[root(i)] = root(j);
    }
  std::set<size_t> roots;
  for (size_t i = 0; i < points.size(); ++i) roots.insert(root(i));
  return static_cast<int>(roots.size());
}

json optional_number(const std::optional<double> &v) { return v ? json(*v) : json(); }
json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(); }

json ci_json(const std::vector<double> &v) {
  const MeanCi c = mean_ci(v);
  return {{"mean", finite_or_null(c.mean)}, {"ci95", finite_or_null(c.half)}, {"n", c.n}};
}

}  // namespace

RunEfficacy run_efficacy(const RunRecord &run, const CampaignRecord &rec) {
  const EngineConfig cfg = distinct_config(rec);
  const uint32_t top = cfg.top_level();
  RunEfficacy out;
  std::vector<std::vector<double>> distinct;
  std::set<int> regions;
  bool all_have_region = true;
  for (const auto &e : run.evaluations) {
    out.total_cost += e.result.cost;
    if ((e.request.level == top || cfg.is_prefix_level(e.request.level)) &&
        is_counterexample(e.result, rec.campaign.evaluation.on_failure)) {
      bool fresh = true;
      for (const auto &p : distinct) fresh = fresh && !same_point(p, e.request.x, cfg);
      if (fresh) {
        distinct.push_back(e.request.x);
        if (!out.first_confirmed_cost) out.first_confirmed_cost = out.total_cost;
        if (e.result.region) regions.insert(*e.result.region);
        else all_have_region = false;
      }
    }
    out.curve_cost.push_back(out.total_cost);
    out.curve_confirmed.push_back(static_cast<double>(distinct.size()));
  }
  out.confirmed = static_cast<int>(distinct.size());
  out.confirmed_per_cost = out.total_cost > 0 ? out.confirmed / out.total_cost : 0.0;
  out.regions_exact = !distinct.empty() && all_have_region;
  out.regions_found = out.regions_exact ? static_cast<int>(regions.size()) : clusters(distinct, rec);
  return out;
}

json to_json(const RunEfficacy &e) {
  return {{"total_cost", e.total_cost},
          {"first_confirmed_cost", optional_number(e.first_confirmed_cost)},
          {"confirmed", e.confirmed},
          {"confirmed_per_cost", e.confirmed_per_cost},
          {"regions_found", e.regions_found},
          {"regions_rule", e.regions_exact ? "exact" : "clusters"}};
}

FirstHit first_hit(const std::vector<std::optional<double>> &hits, const std::vector<double> &censor) {
  FirstHit f;
  f.runs = hits.size();
  // (time, is_event); at equal times events come before censorings (the
  // usual Kaplan–Meier convention: a run censored at t was at risk at t).
  std::vector<std::pair<double, int>> times;
  for (size_t i = 0; i < hits.size(); ++i) {
    if (hits[i]) ++f.found;
    times.push_back(hits[i] ? std::pair{*hits[i], 0} : std::pair{censor[i], 1});
  }
  std::sort(times.begin(), times.end());
  double survival = 1.0;
  size_t at_risk = times.size();
  for (size_t i = 0; i < times.size();) {
    size_t events = 0, j = i;
    for (; j < times.size() && times[j].first == times[i].first; ++j) events += times[j].second == 0;
    if (events) {
      survival *= 1.0 - static_cast<double>(events) / static_cast<double>(at_risk);
      if (survival <= 0.5 + 1e-12) {
        f.median = times[i].first;
        break;
      }
    }
    at_risk -= j - i;
    i = j;
  }
  return f;
}

json method_efficacy(const std::vector<RunEfficacy> &runs) {
  std::vector<double> total, per_cost, confirmed, regions, found_cost, censor;
  std::vector<std::optional<double>> hits;
  for (const auto &r : runs) {
    total.push_back(r.total_cost);
    per_cost.push_back(r.confirmed_per_cost);
    confirmed.push_back(r.confirmed);
    regions.push_back(r.regions_found);
    hits.push_back(r.first_confirmed_cost);
    censor.push_back(r.total_cost);
    if (r.first_confirmed_cost) found_cost.push_back(*r.first_confirmed_cost);
  }
  const FirstHit f = first_hit(hits, censor);
  return {{"total_cost", ci_json(total)},
          {"confirmed", ci_json(confirmed)},
          {"confirmed_per_cost", ci_json(per_cost)},
          {"regions_found", ci_json(regions)},
          {"first_confirmed",
           {{"found", f.found},
            {"runs", f.runs},
            {"median_cost", optional_number(f.median)},
            {"mean_cost_when_found", ci_json(found_cost)}}}};
}

namespace {

std::string ci_text(const json &j, int prec) {
  if (j.at("mean").is_null()) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << j.at("mean").get<double>();
  if (!j.at("ci95").is_null()) os << " ± " << j.at("ci95").get<double>();
  return os.str();
}

}  // namespace

std::string efficacy_table(const std::vector<CampaignRecord> &records) {
  std::ostringstream os;
  std::string last;
  for (const auto &rec : records) {
    if (!rec.campaign.budget.total_cost) continue;
    if (os.tellp() == 0)
      os << std::left << std::setw(22) << "benchmark" << std::setw(14) << "method" << std::right << std::setw(15)
         << "total cost" << std::setw(12) << "found" << std::setw(13) << "median 1st" << std::setw(16)
         << "confirmed" << std::setw(20) << "confirmed / cost" << std::setw(14) << "regions" << "\n";
    for (const auto &m : rec.campaign.methods) {
      std::vector<RunEfficacy> runs;
      for (const auto &r : rec.runs)
        if (r.label == m.label) runs.push_back(run_efficacy(r, rec));
      if (runs.empty()) continue;
      const json e = method_efficacy(runs);
      const json &f = e.at("first_confirmed");
      std::ostringstream found, median;
      found << f.at("found").get<size_t>() << "/" << f.at("runs").get<size_t>();
      if (f.at("median_cost").is_null()) median << "not reached";
      else median << std::fixed << std::setprecision(1) << f.at("median_cost").get<double>();
      const std::string &bench = requirement_of(rec.campaign);
      os << std::left << std::setw(22) << (bench == last ? "" : bench) << std::setw(14) << m.label << std::right
         << pad(ci_text(e.at("total_cost"), 1), 15) << pad(found.str(), 12) << pad(median.str(), 13)
         << pad(ci_text(e.at("confirmed"), 1), 16) << pad(ci_text(e.at("confirmed_per_cost"), 4), 20)
         << pad(ci_text(e.at("regions_found"), 2), 14) << "\n";
      last = bench;
    }
  }
  if (os.tellp() == 0) return "";
  os << "mean ± 95 % CI (Student t) over seeds; total cost includes confirmation runs. found: runs with a confirmed\n"
        "(top-level) counterexample; median 1st: Kaplan-Meier median total cost to the first one (runs without one\n"
        "censored); confirmed: distinct top-level counterexamples; regions: distinct failure regions among them\n"
        "(exact for the analytic benchmarks, single-linkage clusters at 10 % of each range for the environments).\n";
  return os.str();
}

}  // namespace mfal::campaign
