// The figures falsification competitions report (ARCH-COMP FALS): per
// requirement and method, the falsification rate (runs that found a
// violation, out of all runs) and the mean and median number of
// simulations to the first violation, over the runs that found one.
//
// A violation is a top-level evaluation whose robustness is negative (a
// lower-level counterexample counts only once the top level confirms it).
// "Simulations" counts top-level evaluations up to and including the first
// violation, as the competition counts simulations of its one model; for a
// multi-fidelity run the total cost to the same point (every level and
// every confirmation run, in units of one top-level simulation) is given
// beside it, since cheap simulations are not free.
#pragma once

#include "campaign/results.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mfal::campaign {

struct RunFalsification {
  std::optional<size_t> simulations;  // top-level evaluations to the first violation
  std::optional<double> cost;         // total cost to it, in top-level simulations
};
RunFalsification run_falsification(const RunRecord &run, const CampaignRecord &rec);

struct MethodFalsification {
  size_t falsified = 0, runs = 0;
  std::optional<double> mean_simulations, median_simulations;  // over the falsified runs
  std::optional<double> mean_cost, median_cost;
};
MethodFalsification method_falsification(const std::vector<RunFalsification> &runs);

// The requirement a campaign's runs are counted under: its experiment
// (several campaigns may share one), or its name when the experiment is empty.
const std::string &requirement_of(const Campaign &campaign);

// Campaigns by requirement, in the order requirements first appear. The
// report's sections and the table's rows both follow it.
struct RequirementGroup {
  std::string name;
  std::vector<size_t> members;  // indices into the records, in their order
};
std::vector<RequirementGroup> group_by_requirement(const std::vector<const CampaignRecord *> &records);

// One row of the table: a method of one campaign, under its requirement.
struct FalsificationRow {
  std::string requirement;  // requirement_of its campaign
  std::string method;       // the method's label, with its campaign's name when two campaigns share the label
  bool uses_levels = false;  // a multi-fidelity method on several levels: the cost columns apply
  MethodFalsification figures;
};
// The rows of one requirement's campaigns, methods in their campaign's order.
std::vector<FalsificationRow> falsification_rows(const std::string &requirement,
                                                 const std::vector<const CampaignRecord *> &campaigns);
// Every requirement's rows, grouped as group_by_requirement does.
std::vector<FalsificationRow> falsification_rows(const std::vector<const CampaignRecord *> &records);

// The rows as text; a column pair of total cost for the methods that use
// the cheap levels.
std::string falsification_table(const std::vector<CampaignRecord> &records);

}  // namespace mfal::campaign
