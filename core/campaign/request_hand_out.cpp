#include "campaign/request_hand_out.hpp"

#include "common/errors.hpp"

#include <string>

namespace mfal::campaign {

void RequestHandOut::decided(const Request &r) {
  const auto now = Clock::now();
  if (deciding_.empty()) decided_at_ = now;
  deciding_.push_back(r);
  if (now - asking_ >= sync_time_ || now - decided_at_ >= sync_time_) hand_out();
}

void RequestHandOut::hand_out() {
  const auto t = Clock::now();
  writer_.sync();  // every request line (and result before it) on disk before its evaluation starts
  if (!deciding_.empty()) sync_time_ = Clock::now() - t;
  for (const Request &r : deciding_) {
    evaluator_.submit({r.index, r.x, r.level, r.seed});
    in_flight_.emplace(r.index, r);
  }
  deciding_.clear();
}

Request RequestHandOut::finished(uint64_t ticket) {
  const auto it = in_flight_.find(ticket);
  if (it == in_flight_.end())
    throw RuntimeError("evaluator: an outcome for ticket " + std::to_string(ticket) + ", which is not in flight");
  Request r = std::move(it->second);
  in_flight_.erase(it);
  return r;
}

}  // namespace mfal::campaign
