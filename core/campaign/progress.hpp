// Progress of a campaign on stderr: on a terminal one live line rewritten in
// place; otherwise plain lines, at most one every few seconds plus one per
// finished run. Thread-safe (runs of a campaign report from several threads).
#pragma once

#include "campaign/engine.hpp"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace mfal::campaign {

// How much of a run's budget its engine has spent, 0..1: the largest of the
// evaluations of the design and the search against the planned ones (design
// + budget.iterations), the search cost against budget.cost, and the total
// cost, confirmations included, against budget.total_cost — whichever budget
// ends the run first. Confirmations with an iteration budget are not
// planned (their number is unknown in advance).
double budget_spent(const Engine &engine);

struct ProgressUpdate {
  size_t run = 0;  // which run of the campaign (0 .. runs - 1)
  std::string label;
  uint64_t seed = 0;
  Phase phase = Phase::initial;
  int iteration = 0, iterations = 0;  // search iteration and budget
  uint32_t level = 0;
  double best = 0.0;       // lowest top-level robustness so far (NaN: none)
  int counterexamples = 0; // paper count so far
  double cost = 0.0;
  double spent = 0.0;      // budget_spent of the run
  bool finished = false;   // the run is complete
};

class Progress {
 public:
  // quiet: print nothing; clock: seconds since any fixed point (default:
  // the steady clock; tests pass their own).
  Progress(size_t runs, bool quiet, std::FILE *out = stderr, std::function<double()> clock = {});
  // A run starts with `spent` of its budget already spent (a resumed
  // journal): the remaining-time estimate counts only work done here.
  void start(size_t run, double spent);
  void update(const ProgressUpdate &u);
  // A line of its own (a failed evaluation), unless quiet.
  void note(const std::string &line);
  // Ends the live line.
  void finish();

 private:
  // Seconds left at the rate this process has spent budget so far (NaN
  // before anything was spent).
  double remaining(double elapsed) const;

  std::mutex mutex_;
  std::FILE *out_;
  bool tty_, quiet_, dirty_ = false;
  size_t runs_, runs_done_ = 0;
  std::vector<double> spent_, spent_at_start_;  // per run
  std::function<double()> clock_;
  double start_, last_print_;
};

}  // namespace mfal::campaign
