// Evaluations behind one interface. The engine's caller hands out tasks
// (x, level, seed) and takes outcomes back in whatever order they finish;
// whether they run in this process, in worker processes or on MPI ranks is
// the implementation's business:
//
//   InProcessEvaluator   in this process, one at a time (fastest; a plugin
//                        crash or hang takes the host with it)
//   WorkerPool           worker processes on this machine (mfal-worker,
//                        the default): crash, abort, exit() and hang
//                        (timeout) become failed outcomes and the worker is
//                        restarted
//
//   while (/* work left */) {
//     while (ev.in_flight() < ev.capacity() && /* a proposal */) ev.submit(task);
//     Outcome o = ev.wait_any();   // any finished task, by ticket
//   }
//
// A caller that must stay responsive (Ctrl-C) hands wait_any its stop flag,
// or waits in slices of its own: wait_for(limit) returns nothing when no
// task finished within the limit.
//
// A plugin fault is never an exception here: it is an outcome whose
// result.failure says why (reason, message), with the level's cost charged.
// Exceptions mean the host is wrong (a task outside the box, a level out of
// range, a broken precondition) or the machine is (no process could be started).
// One evaluator is used by one thread at a time.
#pragma once

#include "campaign/system.hpp"

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace mfal::evaluation {

// How often a caller waiting for evaluations looks at its stop flag.
inline constexpr std::chrono::milliseconds kStopPoll{100};

// One evaluation to run. Plain data, so it can cross a pipe or an MPI link.
struct Task {
  uint64_t ticket = 0;    // chosen by the caller, returned with the outcome
  std::vector<double> x;  // searched parameters (inside the campaign's box)
  uint32_t level = 0;
  uint64_t seed = 0;
  bool trace = false;     // also record the episode (Outcome::trace): a replay
};

struct Outcome {
  uint64_t ticket = 0;
  campaign::EvalResult result;  // result.failure set when the evaluation failed
  nlohmann::json trace;         // to_json(Trace) when the task asked for it and it succeeded; else null
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Tasks that can be in flight at once (at least 1).
  virtual size_t capacity() const = 0;
  // Tasks submitted whose outcome wait_any has not returned yet.
  virtual size_t in_flight() const = 0;
  // Starts a task. Requires in_flight() < capacity(); throws InputError for
  // an x outside the box or a level out of range (nothing is started).
  virtual void submit(Task task) = 0;
  // Waits at most about `limit` for one in-flight task to finish and returns
  // its outcome, or nothing when none did. Requires in_flight() > 0. An
  // evaluation that runs on the calling thread (in-process) finishes first
  // (or stops at a step: System::stop_when).
  virtual std::optional<Outcome> wait_for(std::chrono::milliseconds limit) = 0;
  // Blocks until one in-flight task is done and returns its outcome, in
  // slices of kStopPoll: after one in which none finished, throws
  // campaign::Interrupted once `stop` (when given) is true. Requires
  // in_flight() > 0.
  Outcome wait_any(const std::atomic<bool> *stop = nullptr);
  // Whether wait_for would return an outcome at once (one is waiting);
  // false when the evaluator cannot tell without blocking. Lets a caller
  // take every finished outcome before it asks for more work.
  virtual bool has_ready() const { return false; }
};

// submit + wait_any for a caller with one evaluation at a time. Requires an
// idle evaluator.
campaign::EvalResult evaluate(Evaluator &evaluator, Task task);

}  // namespace mfal::evaluation
