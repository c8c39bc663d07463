// Where a run's evaluations execute: a pool of workers that take requests
// and hand results back in whatever order they finish. The engine does not
// know which pool it has (one in-process worker, several threads, MPI ranks).
//
// This is run-level glue over System::evaluate; it is the seam where the
// reliability work's Evaluator (core/evaluation/) plugs in.
#pragma once

#include "campaign/journal.hpp"
#include "campaign/system.hpp"

#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace mfal::campaign {

class EvaluationPool {
 public:
  virtual ~EvaluationPool() = default;
  // Requests that can be submitted now without waiting.
  virtual size_t free_slots() const = 0;
  // Starts evaluating `request` (free_slots() > 0).
  virtual void submit(const Request &request) = 0;
  // Blocks until one submitted request has its result (any of them; at
  // least one must be in flight). An evaluation that threw rethrows here.
  virtual std::pair<Request, EvalResult> wait_any() = 0;
};

// `workers` threads, each with the System `make_system` builds for it (plugin
// instances are not shared between threads); workers = 1 evaluates in the
// calling thread inside wait_any.
std::unique_ptr<EvaluationPool> make_thread_pool(size_t workers,
                                                 const std::function<std::unique_ptr<System>()> &make_system);

}  // namespace mfal::campaign
