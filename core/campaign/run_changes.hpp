// What changed between the inputs a run's journal recorded (run_inputs) and
// the campaign that now asks to resume it, named as pointers into the
// campaign file, and whether the run can still continue: only when every
// change raises (or lifts) a budget. The engine's decisions never depend on
// the budget, so a run under a larger budget makes the smaller one's
// decisions first (with confirm "end" up to its confirmations, which come
// after the whole search).
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace mfal::campaign {

struct InputChange {
  std::string pointer;   // into the campaign file: "/budget/iterations", "/methods/1/acquisition"
  std::string was, now;  // compact JSON, or "absent"
  bool budget_growth = false;  // budget.iterations / cost / total_cost raised or lifted
};

// recorded, current: run_inputs of the journal's run and of this one;
// method_pointer: where the run's method is in the campaign file ("/method",
// "/methods/N").
std::vector<InputChange> input_changes(const nlohmann::json &recorded, const nlohmann::json &current,
                                       const std::string &method_pointer);

// Whether the changes are budget growth only (and there is at least one).
bool only_budgets_grew(const std::vector<InputChange> &changes);

// "  campaign.json:/budget/iterations: was 10, now 5 (a smaller budget)", one
// line per change.
std::string describe(const std::vector<InputChange> &changes, const std::string &campaign_file);

}  // namespace mfal::campaign
