#include "evaluation/make_evaluator.hpp"

#include "config/paths.hpp"
#include "evaluation/exec_worker.hpp"
#include "evaluation/in_process.hpp"
#include "evaluation/worker_pool.hpp"

namespace mfal::evaluation {

std::unique_ptr<Evaluator> make_evaluator(const campaign::Campaign &c, const plugin::Registry &registry,
                                          campaign::System &system, size_t capacity) {
  const campaign::Isolation isolation = c.evaluation.isolation;
  if (isolation == campaign::Isolation::in_process) return std::make_unique<InProcessEvaluator>(system);
  std::optional<ExecWorker> exec;
  // A fork would not carry a fork-unsafe plugin's threads: such systems always exec.
  if (isolation == campaign::Isolation::exec || !system.fork_unsafe_plugins().empty())
    exec = ExecWorker{exec_worker_binary(config::executable_dir()), encode_setup(c, registry)};
  return std::make_unique<WorkerPool>(system, capacity, c.evaluation.timeout, std::move(exec));
}

}  // namespace mfal::evaluation
