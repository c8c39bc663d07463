#include "evaluation/in_process.hpp"

#include "common/errors.hpp"
#include "plugin/instances.hpp"

#include <chrono>
#include <cmath>
#include <exception>
#include <limits>

namespace mfal::evaluation {

namespace {

campaign::EvalResult failed(campaign::System &system, uint32_t level, FailureReason reason, std::string message) {
  campaign::EvalResult r;
  r.robustness = std::numeric_limits<double>::quiet_NaN();
  r.cost = system.cost(level);
  r.failure = Failure{reason, std::move(message)};
  return r;
}

}  // namespace

campaign::EvalResult run_guarded(campaign::System &system, const Task &task, campaign::Trace *trace) {
  if (task.level >= system.num_levels())
    throw InputError("level " + std::to_string(task.level) + " out of range (the campaign has " +
                     std::to_string(system.num_levels()) + " levels)");
  system.space().check(task.x);
  const auto start = std::chrono::steady_clock::now();
  campaign::EvalResult r;
  try {
    r = system.evaluate(task.x, task.level, task.seed, trace);
  } catch (const campaign::Interrupted &) {
    throw;  // asked to stop: no plugin failed
  } catch (const plugin::PluginError &e) {
    r = failed(system, task.level, e.status == MFAL_ERR_NUMERICAL ? FailureReason::non_finite : FailureReason::plugin_error,
               e.what());
  } catch (const std::exception &e) {
    r = failed(system, task.level, FailureReason::plugin_error, e.what());
  } catch (...) {
    r = failed(system, task.level, FailureReason::plugin_error, "a plugin threw something that is not a std::exception");
  }
  if (r.ok() && !std::isfinite(r.robustness))
    r = failed(system, task.level, FailureReason::non_finite, "robustness is not finite");
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

Outcome run_task(campaign::System &system, const Task &task) {
  campaign::Trace trace;
  Outcome o{task.ticket, run_guarded(system, task, task.trace ? &trace : nullptr), nullptr};
  if (task.trace && o.result.ok()) o.trace = campaign::to_json(trace);
  return o;
}

void InProcessEvaluator::submit(Task task) {
  if (done_) throw RuntimeError("in-process evaluator: submit while an outcome is waiting (capacity 1)");
  done_ = run_task(system_, task);
}

std::optional<Outcome> InProcessEvaluator::wait_for(std::chrono::milliseconds) {
  if (!done_) throw RuntimeError("in-process evaluator: wait with nothing in flight");
  Outcome o = std::move(*done_);
  done_.reset();
  return o;
}

}  // namespace mfal::evaluation
