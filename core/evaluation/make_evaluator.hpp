// The evaluator a campaign asks for (campaign key "evaluation"): worker
// processes by default, this process on request or when a plugin of the
// system is not fork-safe (its manifest's fork_safe false).
#pragma once

#include "campaign/campaign.hpp"
#include "evaluation/evaluator.hpp"

#include <memory>

namespace mfal::evaluation {

// `capacity`: evaluations in flight at once (worker processes; the
// in-process evaluator always has 1). `system` must outlive the evaluator.
std::unique_ptr<Evaluator> make_evaluator(const campaign::EvaluationSpec &spec, campaign::System &system,
                                          size_t capacity = 1);

}  // namespace mfal::evaluation
