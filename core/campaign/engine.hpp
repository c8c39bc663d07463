// The campaign engine of one run (one method, one seed) with an ask/tell
// surface:
//
//   Engine engine(config, proposer);
//   for (auto req = engine.ask(); req; req = engine.ask())
//     engine.tell(*req, system.evaluate(req->x, req->level, req->seed));
//
// or, with evaluation workers (batch q > 1: up to q requests outstanding):
//
//   for (;;) {
//     for (auto &r : engine.ask(workers.free())) workers.submit(r);
//     if (engine.outstanding() == 0) break;        // the run is complete
//     auto [r, result] = workers.wait_any();       // any order
//     engine.tell(r, result);
//   }
//
// Request i (0-based, the order of asking) is decided from the evaluations
// of requests 0 .. i-q alone, with requests i-q+1 .. i-1 as pending points
// (the proposer fantasises them, kriging believer); results that came back
// early are not looked at before their turn. So the decisions depend on q,
// never on how many workers ran them or in which order they finished: a
// run with q = 4 on one worker and on 64 makes the same requests, and q = 1
// is the sequential search. When the rule for request i yields nothing
// (the search is over and no confirmation is due) while requests are still
// outstanding, request i is decided again once every request is told.
// Every random choice derives from (seed, purpose, iteration), the model is
// refit from the data alone, so a run resumed from its journal — tell the
// journal's evaluations, then keep asking — makes exactly the decisions an
// uninterrupted run makes. Requests and evaluations are plain data.
//
// Order of requests: the initial design (lowest level first); then search
// iterations until the iteration or cost budget is spent (budget.cost counts
// the design and the search; budget.total_cost counts every evaluation, and
// no request — search or confirmation — is made that would exceed it;
// requests still outstanding count at their level's cost); with confirm
// "immediately", a top-level confirmation right after each lower-level
// evaluation with robustness < 0; with confirm "end", after the search,
// the confirmations of the distinct lower-level counterexamples not yet seen
// on the top level, most negative first (a counterexample within
// distinct_tolerance of a point already run on the top level is skipped),
// at most confirm_limit of them. A search iteration whose proposer throws
// evaluates the random method's point of that iteration instead (on the top
// level; Request::proposal_failure says why): a failed proposal costs one
// iteration, never the run.
#pragma once

#include "campaign/campaign.hpp"
#include "campaign/journal.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mfal::campaign {

// The data a proposer sees: every evaluation so far that gave a robustness
// (failed ones are left out: they have no number), in journal order.
struct Observations {
  std::vector<std::vector<double>> x;
  std::vector<uint32_t> level;
  std::vector<double> y;                        // robustness
  std::vector<std::vector<double>> predicates;  // per-predicate robustness
  std::vector<Phase> phase;
  std::vector<int> iteration;                   // the request's iteration
  std::vector<size_t> index;                    // the request's index in the run
  // Asked, not yet visible to this decision (batch q > 1: the requests
  // after the horizon); the proposer fantasises them.
  std::vector<Request> pending;
  size_t asking = 0;                // the index of the request being decided
  std::vector<size_t> search_index;  // search iteration k (1-based) was request search_index[k-1]
  size_t size() const { return y.size(); }
};

struct Proposal {
  std::vector<double> x;
  uint32_t level = 0;
  double fit_time = 0.0, acq_time = 0.0;  // seconds
  // Level scale "auto": the form each modelled component's fit kept (empty otherwise).
  std::vector<model::LevelScale> level_scales;
};

// One BO step: data → next (x, level). Implementations must be a pure
// function of (data, iteration, seed) — see model_step.hpp.
class Proposer {
 public:
  virtual ~Proposer() = default;
  // iteration: 1-based search iteration; seed: derived for this iteration.
  virtual Proposal propose(const Observations &data, int iteration, uint64_t seed) = 0;
};

struct EngineConfig {
  MethodKind method = MethodKind::mfbo;
  uint64_t seed = 0;
  std::vector<double> lower, upper;  // the searched box
  std::vector<double> costs;         // per level, lowest first
  InitialSpec initial;
  BudgetSpec budget;
  ConfirmWhen confirm = ConfirmWhen::end;
  double distinct_tolerance = 0.01;
  std::optional<size_t> confirm_limit;  // confirmations per run; none = no limit
  size_t batch = 1;                      // q: requests outstanding at once
  evaluation::OnFailure on_failure = evaluation::OnFailure::skip;
  // Per level (empty: none): a level whose counterexamples are the top
  // level's without confirmation (System::prefix_levels).
  std::vector<bool> prefix_levels;

  uint32_t num_levels() const { return static_cast<uint32_t>(costs.size()); }
  bool is_prefix_level(uint32_t level) const { return level < prefix_levels.size() && prefix_levels[level]; }
  uint32_t top_level() const { return num_levels() - 1; }
};

EngineConfig engine_config(const Campaign &c, const MethodSpec &m, uint64_t seed, const std::vector<double> &lower,
                           const std::vector<double> &upper, const std::vector<double> &costs);

// Whether an evaluation counts as a counterexample: robustness < 0, or a
// failed evaluation when the campaign's rule says failures count.
bool is_counterexample(const EvalResult &result, evaluation::OnFailure rule);

// The initial design as (level, x) pairs in evaluation order.
std::vector<std::pair<uint32_t, std::vector<double>>> initial_design(const EngineConfig &config);
// What that design costs in total (its levels' costs summed).
double initial_design_cost(const EngineConfig &config);

// Whether two searched points are the same within the tolerance (a fraction
// of each parameter's range).
bool same_point(const std::vector<double> &a, const std::vector<double> &b, const EngineConfig &config);

class Engine {
 public:
  // proposer: required for "mfbo" and "bo", ignored for "random".
  Engine(EngineConfig config, std::unique_ptr<Proposer> proposer);
  ~Engine();

  // Sequential use: the oldest outstanding request if there is one (so with
  // q = 1, asking again before tell returns the same request), else the
  // next one; nothing when the run is complete.
  std::optional<Request> ask();
  // Up to `max` new requests (fewer while decisions wait for results); empty
  // with nothing outstanding means the run is complete.
  std::vector<Request> ask(size_t max);
  // Records the result of `request` (as returned by ask, in any order, or
  // read back from a journal: then ask need not have been called for the
  // next request in order). Telling a request twice is an error.
  void tell(const Request &request, const EvalResult &result);
  // Requests asked and not yet told.
  size_t outstanding() const;

  const EngineConfig &config() const { return config_; }
  // The evaluations told, by index (complete once the run is).
  const std::vector<Evaluation> &evaluations() const { return evaluations_; }
  // Cost of the initial design and the search (what budget.cost counts).
  double search_cost() const;
  // Cost of every evaluation told, confirmations included (what
  // budget.total_cost counts).
  double total_cost() const;
  // Number of search iterations told.
  int iterations_done() const;

 private:
  // Request `index` decided from the results of requests [0, horizon).
  std::optional<Request> decide(size_t index, size_t horizon);
  std::optional<Request> next_confirmation(size_t horizon) const;
  Observations observations(size_t horizon) const;
  // Cost of the requests asked (confirmations only when asked): told ones
  // inside the horizon at their result's cost, the others (in flight, or
  // told after the horizon) at their level's, so what is outstanding counts
  // against the budget and the decision never depends on timing.
  double committed_cost(size_t horizon, bool with_confirmations) const;
  // Whether the budgets leave room for one more evaluation of `cost`:
  // budget.cost for a search request, budget.total_cost for every request.
  bool affordable(double cost, bool search, size_t horizon) const;

  EngineConfig config_;
  std::unique_ptr<Proposer> proposer_;
  std::vector<std::pair<uint32_t, std::vector<double>>> design_;
  std::vector<Request> requests_;                 // every request asked, by index
  std::vector<bool> told_;                        // by index
  std::vector<Evaluation> evaluations_;           // told, sorted by index
  bool search_over_ = false;
};

}  // namespace mfal::campaign
