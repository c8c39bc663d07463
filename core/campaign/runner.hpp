// Running campaigns: every (method, seed) run of a campaign drives an
// Engine against a System and writes its journal; then the results files
// are written from the journals. `mfal run` is this plus argument parsing.
#pragma once

#include "campaign/campaign.hpp"
#include "campaign/system.hpp"
#include "evaluation/evaluator.hpp"
#include "evaluation/worker_hub.hpp"
#include "campaign/results.hpp"
#include "plugin/registry.hpp"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mfal::campaign {

struct RunOptions {
  bool resume = false;  // continue the journals in `out`
  int jobs = 1;         // runs in parallel (threads, one System each)
  bool quiet = false;   // no progress on stderr
  // Evaluations of one run in parallel, at most the method's batch: worker
  // processes (threads, one System each, with isolation "in-process").
  int workers = 1;
  // When set, every run's evaluations go to the evaluator this makes (by the
  // campaign's position in the suite) instead of this process's; it must be
  // safe to call from `jobs` run threads at once (MPI ranks:
  // evaluation/mpi_ranks.hpp).
  std::function<std::unique_ptr<evaluation::Evaluator>(size_t campaign_index)> evaluators;
  // Where the runs' worker processes come from and go back to
  // (evaluation/worker_hub.hpp); nothing: one hub for the whole call, so
  // a suite starts each worker of a system once, not once per run.
  evaluation::WorkerHub *hub = nullptr;
  // When set, checked between evaluations and every evaluation::kStopPoll while they
  // run: once true, every run stops (Ctrl-C) and Interrupted is thrown.
  const std::atomic<bool> *stop = nullptr;
  // Where the campaigns' warnings go (campaign_warnings), from the thread
  // that runs them; without one, stderr unless quiet.
  std::function<void(const std::string &)> warn;
};

// When RunOptions::stop is set, run_campaign and run_suite throw
// Interrupted (system.hpp): the runs stopped at their next evaluation
// boundary (evaluations in worker processes are abandoned, their workers
// killed; one in this process stops at its next step; a proposal in its
// worker process is abandoned within kStopPoll, its worker killed; a model
// fit in this process ends first). The journals hold
// every result that came back and nothing half-written, so a resume
// continues them and ends as the uninterrupted run would; no results files
// are written.

// Runs (or resumes) every run of `campaign` into `out` and writes the
// results files, worst_trace.json and counterexample_traces.json (the
// replays through the campaign's evaluator: counterexample_traces.hpp). Throws InputError when `out` already
// holds results and resume is off, or when a journal belongs to another
// campaign.
CampaignRecord run_campaign(const Campaign &campaign, const plugin::Registry &registry,
                            const std::filesystem::path &out, const RunOptions &options);

// Several campaigns (a suite) into out/<name>/ each; `jobs` runs in
// parallel across all of them. Returns one record per campaign.
std::vector<CampaignRecord> run_suite(const std::vector<Campaign> &campaigns, const plugin::Registry &registry,
                                      const std::filesystem::path &out, const RunOptions &options);

// The campaign files of a folder (sorted, *.json).
std::vector<std::filesystem::path> campaign_files(const std::filesystem::path &folder);

// The comparison table of a suite (the paper's): per experiment and
// method, counterexamples (both counts), top-level evaluations saved
// against the experiment's "bo" method, cost, average minimum top-level
// robustness; mean ± std over seeds. As text and as JSON.
std::string suite_table(const std::vector<CampaignRecord> &records);
nlohmann::json suite_json(const std::vector<CampaignRecord> &records);

}  // namespace mfal::campaign
