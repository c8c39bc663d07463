#include "evaluation/make_evaluator.hpp"

#include "evaluation/exec_worker.hpp"
#include "evaluation/in_process.hpp"
#include "evaluation/worker_pool.hpp"

namespace mfal::evaluation {

std::unique_ptr<Evaluator> make_evaluator(const campaign::Campaign &c, const plugin::Registry &registry,
                                          campaign::System &system, size_t capacity, WorkerHub *hub,
                                          std::vector<std::vector<double>> seen_times) {
  const campaign::Isolation isolation = c.evaluation.isolation;
  if (isolation == campaign::Isolation::in_process) return std::make_unique<InProcessEvaluator>(system);
  // "process" and "exec" alike: mfal-worker processes (worker_pool.hpp: nothing forks).
  const Deadline deadline{c.evaluation.timeout, c.evaluation.automatic_timeout, std::move(seen_times)};
  return std::make_unique<WorkerPool>(system, capacity, deadline,
                                      ExecWorker{exec_worker_binary(), encode_setup(c, registry)}, hub);
}

}  // namespace mfal::evaluation
