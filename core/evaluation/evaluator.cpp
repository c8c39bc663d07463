#include "evaluation/evaluator.hpp"

#include "common/errors.hpp"

namespace mfal::evaluation {

Outcome Evaluator::wait_any(const std::atomic<bool> *stop) {
  for (;;) {
    if (auto o = wait_for(kStopPoll)) return std::move(*o);
    if (stop && stop->load()) throw campaign::Interrupted("interrupted");
  }
}

campaign::EvalResult evaluate(Evaluator &evaluator, Task task) {
  if (evaluator.in_flight() != 0) throw RuntimeError("evaluate: the evaluator is busy");
  evaluator.submit(std::move(task));
  return evaluator.wait_any().result;
}

}  // namespace mfal::evaluation
