// The evaluator a campaign asks for (campaign key "evaluation"): worker
// processes started from the mfal-worker binary by default (isolation
// "process", and "exec", its older name that campaigns may still use);
// this process for isolation "in-process".
#pragma once

#include "campaign/campaign.hpp"
#include "evaluation/evaluator.hpp"
#include "plugin/registry.hpp"

#include <memory>
#include <vector>

namespace mfal::evaluation {

class WorkerHub;

// `capacity`: evaluations in flight at once (worker processes; the
// in-process evaluator always has 1). `system` is `campaign`'s, built from
// `registry`, and must outlive the evaluator. `hub`: where worker processes
// come from and go back to (worker_hub.hpp; nothing: the pool's own).
// `seen_times`: Deadline::seen (worker_pool.hpp). Throws RuntimeError
// when worker processes are needed and the worker binary is missing.
std::unique_ptr<Evaluator> make_evaluator(const campaign::Campaign &campaign, const plugin::Registry &registry,
                                          campaign::System &system, size_t capacity = 1, WorkerHub *hub = nullptr,
                                          std::vector<std::vector<double>> seen_times = {});

}  // namespace mfal::evaluation
