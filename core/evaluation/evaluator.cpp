#include "evaluation/evaluator.hpp"

#include "common/errors.hpp"

namespace mfal::evaluation {

campaign::EvalResult evaluate(Evaluator &evaluator, Task task) {
  if (evaluator.in_flight() != 0) throw RuntimeError("evaluate: the evaluator is busy");
  evaluator.submit(std::move(task));
  return evaluator.wait_any().result;
}

}  // namespace mfal::evaluation
