// Evaluations in the calling process, one at a time: no isolation (a plugin
// that crashes or hangs takes the host with it), no per-evaluation overhead.
#pragma once

#include "evaluation/evaluator.hpp"

#include <optional>

namespace mfal::evaluation {

// Runs one evaluation on `system` and turns every plugin fault (error
// status, non-finite output, any exception) into a failed result; checks
// the task first (InputError for an x outside the box or a bad level). The
// one place that decides what a plugin fault is: worker processes run it too.
// campaign::Interrupted (a stop request) passes through.
campaign::EvalResult run_guarded(campaign::System &system, const Task &task, campaign::Trace *trace = nullptr);

// run_guarded as an outcome: with the task's trace when it asked for one and
// the evaluation succeeded. What every evaluator runs for a task.
Outcome run_task(campaign::System &system, const Task &task);

class InProcessEvaluator : public Evaluator {
 public:
  // `system` must outlive the evaluator.
  explicit InProcessEvaluator(campaign::System &system) : system_(system) {}
  size_t capacity() const override { return 1; }
  size_t in_flight() const override { return done_ ? 1 : 0; }
  void submit(Task task) override;
  std::optional<Outcome> wait_for(std::chrono::milliseconds limit) override;

 private:
  campaign::System &system_;
  std::optional<Outcome> done_;  // run at submit, handed back by wait_any
};

}  // namespace mfal::evaluation
