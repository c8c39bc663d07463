// The evaluator a campaign asks for (campaign key "evaluation"): worker
// processes by default, forked, or exec'ed (the mfal-worker binary) for
// isolation "exec" and when a plugin of the system is not fork-safe (its
// manifest's fork_safe false); this process for isolation "in-process".
#pragma once

#include "campaign/campaign.hpp"
#include "evaluation/evaluator.hpp"
#include "plugin/registry.hpp"

#include <memory>

namespace mfal::evaluation {

// `capacity`: evaluations in flight at once (worker processes; the
// in-process evaluator always has 1). `system` is `campaign`'s, built from
// `registry`, and must outlive the evaluator. Throws RuntimeError when
// exec'ed workers are needed and the worker binary is missing.
std::unique_ptr<Evaluator> make_evaluator(const campaign::Campaign &campaign, const plugin::Registry &registry,
                                          campaign::System &system, size_t capacity = 1);

}  // namespace mfal::evaluation
