#include "evaluation/make_evaluator.hpp"

#include "evaluation/in_process.hpp"
#include "evaluation/worker_pool.hpp"

namespace mfal::evaluation {

std::unique_ptr<Evaluator> make_evaluator(const campaign::EvaluationSpec &spec, campaign::System &system,
                                          size_t capacity) {
  // A plugin that cannot run in a fork (check_campaign refused an explicit
  // "process" for it) evaluates here.
  if (spec.isolation == campaign::Isolation::in_process || !system.fork_unsafe_plugins().empty())
    return std::make_unique<InProcessEvaluator>(system);
  return std::make_unique<WorkerPool>(system, capacity, spec.timeout);
}

}  // namespace mfal::evaluation
