#include "analysis/falsification_table.hpp"

#include "analysis/stats.hpp"

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>

namespace mfal::campaign {
namespace {

double mean_of(const std::vector<double> &v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string number(const std::optional<double> &v) {
  if (!v) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << *v;
  return os.str();
}

}  // namespace

RunFalsification run_falsification(const RunRecord &run, const CampaignRecord &rec) {
  const uint32_t top = static_cast<uint32_t>(rec.system.costs.size() - 1);
  const double top_cost = rec.system.costs.back();
  RunFalsification out;
  size_t simulations = 0;
  double cost = 0.0;
  for (const auto &e : run.evaluations) {
    cost += e.result.cost;
    if (e.request.level != top) continue;
    ++simulations;
    if (is_counterexample(e.result, rec.campaign.evaluation.on_failure)) {
      out.simulations = simulations;
      out.cost = cost / top_cost;
      break;
    }
  }
  return out;
}

MethodFalsification method_falsification(const std::vector<RunFalsification> &runs) {
  MethodFalsification m;
  m.runs = runs.size();
  std::vector<double> sims, costs;
  for (const auto &r : runs)
    if (r.simulations) {
      ++m.falsified;
      sims.push_back(static_cast<double>(*r.simulations));
      costs.push_back(*r.cost);
    }
  if (!sims.empty()) {
    m.mean_simulations = mean_of(sims);
    m.median_simulations = median_of(sims);
    m.mean_cost = mean_of(costs);
    m.median_cost = median_of(costs);
  }
  return m;
}

const std::string &requirement_of(const Campaign &campaign) {
  return campaign.experiment.empty() ? campaign.name : campaign.experiment;
}

std::vector<RequirementGroup> group_by_requirement(const std::vector<const CampaignRecord *> &records) {
  std::vector<RequirementGroup> groups;
  std::map<std::string, size_t> group_of;
  for (size_t i = 0; i < records.size(); ++i) {
    const std::string &req = requirement_of(records[i]->campaign);
    const auto [at, added] = group_of.emplace(req, groups.size());
    if (added) groups.push_back({req, {}});
    groups[at->second].members.push_back(i);
  }
  return groups;
}

std::vector<FalsificationRow> falsification_rows(const std::string &requirement,
                                                 const std::vector<const CampaignRecord *> &campaigns) {
  std::map<std::string, size_t> campaigns_with_label;
  for (const CampaignRecord *rec : campaigns)
    for (const auto &m : rec->campaign.methods) ++campaigns_with_label[m.label];
  std::vector<FalsificationRow> rows;
  for (const CampaignRecord *rec : campaigns)
    for (const auto &m : rec->campaign.methods) {
      std::vector<RunFalsification> runs;
      for (const auto &r : rec->runs)
        if (r.label == m.label) runs.push_back(run_falsification(r, *rec));
      if (runs.empty()) continue;
      FalsificationRow row;
      row.requirement = requirement;
      row.method = campaigns_with_label[m.label] > 1 ? m.label + " (" + rec->campaign.name + ")" : m.label;
      row.uses_levels = rec->system.costs.size() > 1 && m.kind == MethodKind::mfbo;
      row.figures = method_falsification(runs);
      rows.push_back(std::move(row));
    }
  return rows;
}

std::vector<FalsificationRow> falsification_rows(const std::vector<const CampaignRecord *> &records) {
  std::vector<FalsificationRow> rows;
  for (const RequirementGroup &g : group_by_requirement(records)) {
    std::vector<const CampaignRecord *> campaigns;
    for (size_t i : g.members) campaigns.push_back(records[i]);
    for (auto &row : falsification_rows(g.name, campaigns)) rows.push_back(std::move(row));
  }
  return rows;
}

std::string falsification_table(const std::vector<CampaignRecord> &records) {
  std::vector<const CampaignRecord *> pointers;
  for (const auto &rec : records) pointers.push_back(&rec);
  std::ostringstream os;
  os << std::left << std::setw(22) << "requirement" << std::setw(16) << "method" << std::right << std::setw(8) << "FR"
     << std::setw(12) << "mean sims" << std::setw(14) << "median sims" << std::setw(12) << "mean cost" << std::setw(14)
     << "median cost" << "\n";
  std::string last;
  for (const auto &row : falsification_rows(pointers)) {
    const MethodFalsification &f = row.figures;
    os << std::left << std::setw(22) << (row.requirement == last ? "" : row.requirement) << std::setw(16) << row.method
       << std::right << pad(std::to_string(f.falsified) + "/" + std::to_string(f.runs), 8)
       << pad(number(f.mean_simulations), 12) << pad(number(f.median_simulations), 14)
       << pad(row.uses_levels ? number(f.mean_cost) : "", 12) << pad(row.uses_levels ? number(f.median_cost) : "", 14)
       << "\n";
    last = row.requirement;
  }
  os << "FR: runs with a top-level violation (robustness < 0) out of all runs; sims: top-level simulations up to and\n"
        "including the first violation, mean and median over the runs with one; cost: the total cost to it (every\n"
        "level and confirmation run) in top-level simulations, for the methods that use the cheap levels.\n";
  return os.str();
}

}  // namespace mfal::campaign
