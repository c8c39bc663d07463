// The episodes behind a campaign's counterexamples, replayed on the top
// level after the runs (so the report can show each one's signals):
//   worst_trace.json            the lowest top-level robustness
//   counterexample_traces.json  the first kTracedCounterexamples distinct
//                               confirmed counterexamples, in
//                               counterexamples.json order, each with its id
// Each entry: label, seed, evaluation, level, robustness (the journal's),
// formula, predicates, and either replayed_robustness and the trace
// (system.hpp), or, when the replay failed (a crash or a hang in its
// worker process, a plugin error), replay_failure {reason, message} and no
// trace. The replays are evaluations like the run's: the runner hands them
// to the campaign's evaluator (worker processes with its timeout, unless
// the campaign runs in process), so a plugin that crashes on a replay costs
// that trace, never the campaign.
#pragma once

#include "campaign/results.hpp"
#include "evaluation/evaluator.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mfal::campaign {

constexpr size_t kTracedCounterexamples = 30;

// One evaluation of the journals to replay.
struct Replay {
  const RunRecord *run;
  const Evaluation *evaluation;
  std::optional<size_t> counterexample;  // its id in counterexamples.json; nothing: the worst evaluation
};

// The worst top-level evaluation first (when there is one ok), then the
// counterexamples counterexample_traces.json is for.
std::vector<Replay> replays_of(const CampaignRecord &rec);

// The task that replays `r` with its trace, under `ticket`.
evaluation::Task replay_task(const Replay &r, uint64_t ticket);

// The entry of `r` given the outcome of its replay_task.
nlohmann::json replay_entry(const CampaignRecord &rec, const Replay &r, const evaluation::Outcome &replayed);

// "counterexample 3 (MF-BO seed 2, evaluation 17): its replay failed: crash: ..."
// for an entry with a replay_failure.
std::string replay_failure_line(const nlohmann::json &entry);

// Writes worst_trace.json and counterexample_traces.json (each only when it
// has an entry) from the entries of replays_of's order. Returns the entries
// whose replay failed.
std::vector<nlohmann::json> write_replayed_traces(const std::vector<Replay> &replays,
                                                  const std::vector<nlohmann::json> &entries,
                                                  const std::filesystem::path &out);

}  // namespace mfal::campaign
