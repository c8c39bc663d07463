// Failure search's phase rule (config `phase`: "auto", the `falsify`
// preset's, with every failing probe confirmed at once; the plugin's default
// is "coverage", the value of failure_search.cpp throughout). With
// `confirm: never` the rule did worse on the benchmark family: it finds a
// cheap failure sooner, but the coverage value's next top-level run goes
// beside the failing probe, not on it. Confirmed where it failed, the first
// real counterexample comes sooner (docs/benchmarks-family.md).
//
// search    no observation below 0 on a level the model has not cut, no confirmed
//           counterexample. With rare failures P(f_T(x) < 0) is then tiny
//           everywhere: the coverage values underflow to 0 or differ by
//           less than the optimiser's flatness tolerance, and the optimiser
//           falls back to a top-level LCB point at the top level's cost.
//           The search value is the coverage currency, expected confirmed
//           counterexamples per unit of cost, in the log domain:
//             top level T   L = log(phi e) + log Phi(-m / s) - log c_T
//             lower level l L = max(log R_l - log(c_l + c_T G_l),
//                                   log P_l - log(c_l + c_T P_l))
//           with e the evidence gate, (R_l, G_l) the probe-then-confirm
//           lookahead (log G_l from log Phi, R_l taken as threshold G_l
//           where it underflows: it lies between the two) and P_l = P(y_l(x)
//           < 0), the chance that the probe shows a failure of its own level
//           (which ends the search phase), so the cheap level's minimum is
//           sought even where the model does not yet trust the level. The
//           value returned is exp(L / kSearchCompression): monotone in L,
//           the same ranking, never 0 above L = -11 900.
//           The spend balance (config `search_balance`, on): a lower level l
//           is worth probing only while what its probes have cost the fit
//           is at most what the top level has cost plus one top-level run,
//           n_l f c_T <= S_T + c_T (n_l probes, f = probe_cost_floor, each
//           probe one more observation for the fit; S_T = n_T c_T): at
//           most 1 / f probes per top-level run; past that the probe is
//           worth 0 and the search runs the top level. Before the first
//           failure it is unknown which level will show one first, and
//           where a cheap level keeps answering safe its probe value does
//           not fall (the model stays uncertain somewhere in a large box):
//           the search probed until the iteration cap, the fit's budget
//           (at most 400 iterations: at cost ratios above 1 / f the cap,
//           not the cost, ends a run of probes). Balanced, what the search
//           spends before a failure on each side stays within what it
//           spends on the other plus one top run (the ski-rental bound on
//           the cost to the first failure), and a run of probes cannot use
//           the iterations up with the budget unspent. Where a probe costs
//           more than f c_T (cost ratios up to 1 / f) its simulation, not
//           the fit, is what it costs, and 1 / f probes per top run rarely
//           bind there. f = 0: no balance.
//           The probes' lead (config `probe_lead`, off; the falsify
//           preset's on): a top-level run is worth 0 while the top level
//           has cost more than the probes, each at probe_cost (max(c_l,
//           f c_T)), minus one top-level run (S_T + c_T > S_P), unless no
//           lower level may be probed (all cut, past their balance or
//           capped by their share).
//           Before any failure the top level's value is an extrapolation
//           from a few cheap points, and probes at a tenth of its cost or
//           less usually find the first cheap failure for less than one
//           top-level run (docs/benchmarks-family.md).
// coverage  the first failure seen (on a level not cut) or confirmed: the value of
//           failure_search.cpp (gate, lookahead, penalised neighbourhoods),
//           bit for bit.
//
// "search" or "coverage" pin one phase throughout.
#pragma once

#include "gaussian.hpp"
#include "lookahead.hpp"
#include "spend.hpp"

#include <mfal/cpp/errors.hpp>
#include <mfal/cpp/model_view.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace mfal::plugins::failure_search {

enum class Phase { search, coverage };
enum class PhaseRule { automatic, search, coverage };

constexpr double kSearchCompression = 16.0;

inline PhaseRule parse_phase_rule(const std::string &s) {
  if (s == "auto") return PhaseRule::automatic;
  if (s == "search") return PhaseRule::search;
  if (s == "coverage") return PhaseRule::coverage;
  throw mfal::sdk::InvalidArgument("config: /phase must be \"auto\", \"search\" or \"coverage\"");
}

inline Phase phase_of(PhaseRule rule, bool failure_seen) {
  if (rule == PhaseRule::search) return Phase::search;
  if (rule == PhaseRule::coverage) return Phase::coverage;
  return failure_seen ? Phase::coverage : Phase::search;
}

// The spend balance: whether a lower level's probes have cost the fit more
// than the top level has cost plus one top-level run (spent_level >
// spent_top + c_top), so that the search phase runs the top level next.
inline bool probes_overspent(double spent_level, double spent_top, double c_top) {
  return spent_level > spent_top + c_top;
}

// Per level, whether the balance stops its probes, from the model's
// observations; a probe costs the fit probe_floor c_T.
inline std::vector<bool> overspent_levels(const mfal::sdk::ModelView &model, double probe_floor) {
  const uint32_t top = model.top_level();
  const std::vector<double> spent =
      spend_of(model, [&](uint32_t level) { return level == top ? model.cost(top) : probe_floor * model.cost(top); })
          .per_level;
  std::vector<bool> over(model.num_levels(), false);
  for (uint32_t l = 0; l < top; ++l) over[l] = probes_overspent(spent[l], spent[top], model.cost(top));
  return over;
}

// The probes' lead: whether the top level waits, having cost more than the
// probes minus one top-level run (spent_top + c_top > spent_probes).
inline bool top_waits(double spent_probes, double spent_top, double c_top) {
  return spent_top + c_top > spent_probes;
}

// The probes' lead from the model's observations, a probe of level l at
// probe_cost(l) (the plugin's: at least probe_floor c_T); probe_allowed(l):
// level l may be probed now.
template <class ProbeCost, class ProbeAllowed>
bool top_waits_for_probes(const mfal::sdk::ModelView &model, ProbeCost probe_cost, ProbeAllowed probe_allowed) {
  const uint32_t top = model.top_level();
  bool any = false;
  for (uint32_t l = 0; l < top && !any; ++l) any = probe_allowed(l);
  if (!any) return false;
  const double c_top = model.cost(top);
  const Spend s = spend_of(model, [&](uint32_t level) { return level == top ? c_top : probe_cost(level); });
  return top_waits(s.all - s.per_level[top], s.per_level[top], c_top);
}

// exp(L / kSearchCompression) for a log value L (0 for L = -inf).
inline double search_value(double log_value) { return std::exp(log_value / kSearchCompression); }

// L of a top-level run before the gate and penalty: log P(f_T < 0) - log c_T.
inline double search_log_top(double mean, double sd, double cost) {
  if (!(sd > 0.0)) return mean < 0.0 ? -std::log(cost) : -std::numeric_limits<double>::infinity();
  return acquisition::normal_log_cdf(-mean / sd) - std::log(cost);
}

// L of a probe of level l (cost c_level) followed by the lookahead's
// confirmation on the top level (cost c_top).
inline double search_log_probe(double mean, double sd, double beta, double threshold, double threshold_quantile,
                               int intervals, double c_level, double c_top) {
  const ProbeOutcome probe = probe_then_confirm(mean, sd, beta, threshold, threshold_quantile, intervals);
  beta = std::min(std::abs(beta), sd);
  double log_go = -std::numeric_limits<double>::infinity(), log_reward = log_go;
  if (probe.reward > 1e-300) {
    log_go = std::log(probe.go);
    log_reward = std::log(probe.reward);
  } else if (beta > 1e-12 * sd) {  // both underflow: G from log Phi, R ~ threshold G
    const double sd_post = std::sqrt(std::max(sd * sd - beta * beta, 0.0));
    log_go = acquisition::normal_log_cdf((-mean - sd_post * threshold_quantile) / beta);
    log_reward = log_go + (sd_post > 0.0 ? std::log(threshold) : 0.0);
  }
  return log_reward - std::log(c_level + c_top * std::exp(log_go));
}

// L of a probe valued by the chance that the level itself shows a failure
// there (y_l ~ N(mean_level, var_observed)), which hands the search over to
// coverage, per its cost and the confirmation that would follow.
inline double search_log_level_failure(double mean_level, double var_observed, double c_level, double c_top) {
  const double sd = std::sqrt(std::max(var_observed, 0.0));
  if (!(sd > 0.0)) return mean_level < 0.0 ? -std::log(c_level + c_top) : -std::numeric_limits<double>::infinity();
  const double log_p = acquisition::normal_log_cdf(-mean_level / sd);
  return log_p - std::log(c_level + c_top * std::exp(log_p));
}

}  // namespace mfal::plugins::failure_search
