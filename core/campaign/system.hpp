// The system under test at each fidelity level: simulator + controller +
// specification, resolved from a campaign through the plugin registry.
//
// evaluate(x, level, seed) is a pure function of its arguments and the
// plugin configurations: every instance is reset at the start of an episode
// and episodes carry no state from one to the next, so an evaluation can
// move to a worker process, another machine or a Python caller unchanged.
#pragma once

#include "campaign/campaign.hpp"
#include "common/errors.hpp"
#include "evaluation/failure.hpp"
#include "plugin/registry.hpp"

#include <mfal/cpp/specification.hpp>

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mfal::campaign {

// The searched box and how a searched point becomes the simulator's full
// parameter vector and its input signals. A point is the searched
// parameters (index.size() of them) followed by each input's parameters
// (its control points, then any searched switches), inputs in the
// simulator's declared order.
struct Space {
  std::vector<std::string> names;     // searched parameters, then "u[j]" (and "u.switch[k]")
  std::vector<double> lower, upper;   // their bounds
  std::vector<std::string> all_names; // every simulator parameter
  std::vector<double> base;           // full vector: fixed values / defaults
  std::vector<size_t> index;          // searched parameter i → position in the full vector
  std::vector<InputSignal> inputs;    // the simulator's inputs, declared order
  std::vector<size_t> input_offset;   // where input k's parameters start in x

  size_t dim() const { return names.size(); }
  std::vector<double> full(const std::vector<double> &x) const;
  // Each input's switching times at x (InputSignal::switching_times), which
  // an evaluation computes once, for input_values.
  std::vector<std::vector<double>> switching_times(const std::vector<double> &x) const;
  // Every input's value at time t (one per input, declared order) into out.
  void input_values(const std::vector<double> &x, const std::vector<std::vector<double>> &switches, double t,
                    double *out) const;
  // Checks x has dim() values inside the box (InputError naming the param).
  void check(const std::vector<double> &x) const;
};

struct EvalResult {
  double robustness = 0.0;         // NaN when failed
  std::vector<double> predicates;  // one per specification predicate; empty when failed
  uint64_t steps = 0;
  double cost = 0.0;               // charged whether it failed or not
  double wall_time = 0.0;          // seconds
  std::optional<evaluation::Failure> failure;  // set: the evaluation failed
  // The simulator's `region` signal at the episode's last step, when it has
  // one: the known failure region of the point (analytic benchmarks).
  std::optional<int> region;
  // Why the evaluation had to be run again (its worker was killed from
  // outside); empty when it ran once.
  std::string retried;

  bool ok() const { return !failure; }
};

// One episode as `mfal simulate --out` writes it.
struct Trace {
  std::vector<std::string> obs_names, signal_names, param_names;
  std::vector<double> params;
  std::vector<std::vector<double>> observations, actions, signals;  // signals: one row per step
  std::vector<double> rewards;
  std::vector<std::string> input_names;      // the simulator's input signals
  std::vector<std::vector<double>> inputs;   // their values, one row per signals row
  std::optional<uint64_t> terminated_at;  // step index at which it terminated
  bool truncated = false;
  double time_step = 0.0;
  uint64_t step_limit = 0;  // the most steps the episode could have run (0: unknown)
};
nlohmann::json to_json(const Trace &t);

// A stop request (Ctrl-C) seen in the middle of a run: not a fault of any
// plugin, so no evaluation records it.
struct Interrupted : RuntimeError {
  using RuntimeError::RuntimeError;
};

class System {
 public:
  // Creates one simulator, controller and specification per level. Throws
  // InputError when an id is unknown, the levels' parameters differ, a
  // searched or fixed parameter does not exist, or fidelities do not increase.
  System(const Campaign &campaign, const plugin::Registry &registry);
  ~System();
  System(System &&) noexcept;

  uint32_t num_levels() const;
  uint32_t top_level() const { return num_levels() - 1; }
  const Space &space() const { return space_; }
  double cost(uint32_t level) const;
  std::vector<double> costs() const;
  const std::string &simulator_id(uint32_t level) const;
  // The specification (formula, predicate texts, min/max tree).
  const sdk::SpecificationDescription &specification() const;
  size_t num_predicates() const { return specification().predicate_texts.size(); }
  // Per level: whether its counterexamples are the top level's without a
  // confirmation run: its simulator computes the first part of the top
  // level's episode (manifest "prefix_of") and the specification's
  // robustness is bounded from above by any prefix's (prefix_monotone).
  const std::vector<bool> &prefix_levels() const { return prefix_levels_; }

  // One closed-loop episode at `level` from searched point x. When `trace`
  // is given it receives the whole episode. Throws RuntimeError if a plugin
  // fails, InputError for an x outside the box or a level out of range.
  EvalResult evaluate(const std::vector<double> &x, uint32_t level, uint64_t seed, Trace *trace = nullptr);

  // While `flag` is set and true, evaluate throws Interrupted before its
  // next step: an episode in this process stops as soon as asked.
  void stop_when(const std::atomic<bool> *flag) { stop_ = flag; }

 private:
  struct Level;
  void add_inputs(const Campaign &c);
  std::vector<std::unique_ptr<Level>> levels_;
  Space space_;
  uint64_t max_steps_ = 0;
  std::vector<bool> prefix_levels_;
  const std::atomic<bool> *stop_ = nullptr;
};

}  // namespace mfal::campaign
