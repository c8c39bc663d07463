// Evaluations from Python as `mfal run` makes them: the campaign's
// evaluation.isolation and timeout (worker processes by default), so a
// plugin that crashes or hangs costs a failed result, not the user's Python.
#pragma once

#include "campaign/campaign.hpp"
#include "campaign/system.hpp"
#include "evaluation/evaluator.hpp"
#include "evaluation/make_evaluator.hpp"

#include <atomic>
#include <memory>

namespace mfal::python {

class CampaignEvaluator {
 public:
  // All three must outlive the evaluator.
  CampaignEvaluator(const campaign::Campaign &campaign, const plugin::Registry &registry, campaign::System &system)
      : campaign_(campaign), registry_(registry), system_(system) {}

  // One evaluation (the worker processes start at the first). Once `stop`
  // is true, Interrupted within kStopPoll: an evaluation in a worker process
  // is abandoned and its worker ended, one in this process stops at its next
  // step (System::stop_when: the caller points the system at `stop`).
  campaign::EvalResult operator()(const evaluation::Task &task, const std::atomic<bool> *stop = nullptr) {
    if (!evaluator_) evaluator_ = evaluation::make_evaluator(campaign_, registry_, system_);
    evaluator_->submit(task);
    try {
      return evaluator_->wait_any(stop).result;
    } catch (const campaign::Interrupted &) {
      evaluator_.reset();  // ends a worker still busy; the next evaluation starts one anew
      throw;
    }
  }

 private:
  const campaign::Campaign &campaign_;
  const plugin::Registry &registry_;
  campaign::System &system_;
  std::unique_ptr<evaluation::Evaluator> evaluator_;
};

}  // namespace mfal::python
