// How a run hands its decided requests to its evaluator: each only once
// its request line (and every result line before it) is on disk, and many
// under one fsync when decisions come fast.
//
// A decided request waits for the next decision only while decisions are
// quicker than an fsync and for no longer than one: fast decisions (random
// search, many workers) share an fsync, and a slow one (a model's proposal)
// goes out as soon as it is made. Which requests share an fsync changes no
// result: the journal's lines and the engine's decisions are the same.
#pragma once

#include "campaign/journal.hpp"
#include "evaluation/evaluator.hpp"

#include <chrono>
#include <cstdint>
#include <map>
#include <vector>

namespace mfal::campaign {

class RequestHandOut {
 public:
  // Both must outlive the hand-out.
  RequestHandOut(JournalWriter &writer, evaluation::Evaluator &evaluator) : writer_(writer), evaluator_(evaluator) {}

  // Whether one more decided request would fit the evaluator.
  bool room() const { return evaluator_.in_flight() + deciding_.size() < evaluator_.capacity(); }
  // Called just before a decision (Engine::ask) starts.
  void asking() { asking_ = Clock::now(); }
  // A decided request whose line (if it has one) is written, unsynced: it
  // waits for the next decision, or everything waiting goes out now.
  void decided(const Request &r);
  // One fsync, then every waiting request to the evaluator.
  void hand_out();
  // The in-flight request of an outcome's ticket, taken off the list;
  // RuntimeError for a ticket that is not in flight.
  Request finished(uint64_t ticket);

 private:
  using Clock = std::chrono::steady_clock;
  JournalWriter &writer_;
  evaluation::Evaluator &evaluator_;
  std::map<uint64_t, Request> in_flight_;  // by ticket: the request's index
  std::vector<Request> deciding_;          // decided, line written, not yet on disk
  Clock::time_point asking_;               // when the current decision started
  Clock::time_point decided_at_;           // when the first of deciding_ was decided
  Clock::duration sync_time_{};            // what the last fsync of request lines took
};

}  // namespace mfal::campaign
