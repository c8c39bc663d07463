#include "evaluation/make_evaluator.hpp"

#include "evaluation/in_process.hpp"
#include "evaluation/worker_pool.hpp"

namespace mfal::evaluation {

std::unique_ptr<Evaluator> make_evaluator(const campaign::EvaluationSpec &spec, campaign::System &system,
                                          size_t capacity) {
  if (spec.isolation == campaign::Isolation::in_process) return std::make_unique<InProcessEvaluator>(system);
  return std::make_unique<WorkerPool>(system, capacity, spec.timeout);
}

}  // namespace mfal::evaluation
