// The exploration share (config `explore_share` q, 0: off; the falsify
// preset's 0.25). After the first confirmed counterexample the coverage
// value harvests the region it has found: a top-level run where the model
// is sure of a failure is worth more than any probe elsewhere (P_T / c_T
// against at most P_l / (c_l + c_T P_l)), and in 10-20 dimensions a found
// region's counterexamples lie far outside the penalty's ball, so the
// search stays in the first region it finds; where that region is thin,
// its lookahead probes instead wander the box, hundreds of them, until the
// iteration cap ends the run with its cost unspent (benchmark family,
// instance 3: 400 iterations, 19.9 of 30 top-level runs' worth spent). With
// lower levels the share splits what is spent after the first failing
// top-level observation between harvesting and exploring:
//
//   exploring = sum_l n_l c'_l + r c_T,   harvesting = (n_T - r) c_T,
//
// n_l probes of level l at the value's cost c'_l (probe_cost: at least
// probe_cost_floor of a top-level run), n_T top-level runs, r of them safe
// runs at a probe's point (a failing probe's confirmation that refuted it:
// at a shifted cheap level most of what exploring costs). While exploring
// <= q harvesting the iteration explores: a top-level run is worth 0 and a
// probe of level l at x its own failure chance away from the found regions,
//
//   L = log(phi (1 - connected(x)) s_l(x)) + log P_l - log(c'_l + c_T P_l),
//
// returned as phase.hpp's search_value(L), with connected(x) the region
// discount's (region_discount.hpp) at k = 1 (the model's failure chance
// half way to the nearest confirmed counterexample), s_l the level rule's
// sign skill and P_l = P(y_l(x) < 0); a failing probe is confirmed at once
// (confirm: immediately). Past the share no lower level is probed and a
// top-level run keeps its coverage value, bit for bit. So after the first
// confirmation at most a share q / (1 + q) of the cost (plus one iteration)
// goes to exploring, probes and iterations are bounded by the top-level
// runs (at q = 0.25, 7.5 probes per top-level run at 1:30 and above, 0.75
// at 1:3), and harvesting keeps the rest. A level whose counterexamples
// count as found (prefix_levels.hpp) keeps its own value throughout.
#pragma once

#include "level_evidence.hpp"
#include "within_tolerance.hpp"

#include <mfal/cpp/model_view.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace mfal::plugins::failure_search {

// off: share 0 or no failing top-level observation yet; due: this iteration
// explores; spent: it harvests.
enum class Exploration { off, due, spent };

// The share's state from the model's observations (in the order made):
// after the first failing top-level observation, a probe costs
// probe_cost(level) and a safe top-level run within the distinct tolerance
// of an earlier lower-level observation (a failing probe's confirmation)
// costs c_T on the exploring side; every other top-level run c_T on the
// harvesting side. width: the box's widths.
template <class ProbeCost>
Exploration exploration_due(const mfal::sdk::ModelView &model, double share, const std::vector<double> &width,
                            ProbeCost probe_cost) {
  if (!(share > 0.0)) return Exploration::off;
  const uint32_t top = model.top_level();
  const double tolerance = model.distinct_tolerance();
  std::vector<double> x;
  std::vector<std::vector<double>> probed;
  uint32_t level;
  double y;
  bool after = false;
  double exploring = 0.0, harvesting = 0.0;
  for (size_t i = 0; i < model.num_observations(); ++i) {
    model.observation(i, x, level, y);
    if (level != top) {
      if (after) exploring += probe_cost(level);
      probed.push_back(x);
      continue;
    }
    if (!after) {
      after = y < 0.0;
      continue;
    }
    const auto refutes = [&](const std::vector<double> &p) {
      return within_tolerance(x.data(), p.data(), width, tolerance);
    };
    if (y >= 0.0 && std::any_of(probed.begin(), probed.end(), refutes)) exploring += model.cost(top);
    else harvesting += model.cost(top);
  }
  if (!after) return Exploration::off;
  return exploring <= share * harvesting ? Exploration::due : Exploration::spent;
}

// Per lower level, whether the share may spend on it: while the chance
// that its failures are more often refuted than confirmed
// (level_evidence.hpp) stays below `doubt`; doubt 1 never stops a level
// (the tail rounds to 1 after some fifty refutations). failures[l]: level l's.
inline std::vector<bool> explorable_levels(const std::vector<FailureEvidence> &failures, double doubt) {
  std::vector<bool> out(failures.size());
  for (size_t l = 0; l < failures.size(); ++l) out[l] = doubt >= 1.0 || chance_misleading(failures[l]) < doubt;
  return out;
}

}  // namespace mfal::plugins::failure_search
