// Proposals in a worker process: with worker isolation ("process", the
// default) the BO step of mfbo and bo — the model fit, and the acquisition
// plugin with its optimiser — runs in an mfal-worker process of its own, so
// an acquisition that crashes, aborts, exits or hangs costs that proposal,
// never the campaign.
//
// The worker gets the evaluation workers' setup frame (exec_worker.hpp)
// with a "proposer" member, {"method": its index in the campaign's
// methods, "seed": the run seed, "costs": the host's level costs (measured
// ones included), "run_hash": the run's (it refuses another run's)}; it builds the System and the proposer make_proposer
// builds in process, says it is ready, then answers proposal frames (the
// frames of worker_protocol.hpp, JSON text):
//   request  {"iteration", "seed", "data": Observations}
//   reply    {"x", "level", "fit_time", "acq_time"} or {"error": message}
// Same code, same data: the proposals are the in-process ones, bit for bit,
// and so is the message of a proposal that fails by an error.
//
// A proposal the worker does not answer within evaluation.proposal_timeout
// (its worker is then killed), or that its worker dies in (the signal, and
// the plugin call it was in), throws RuntimeError: the engine evaluates the
// random method's point of that iteration instead and records why
// (Request::proposal_failure). The next proposal gets a fresh worker. A
// worker killed from outside (killed_from_outside: not by mfal, not by a
// fault) gets the proposal once more on a fresh one, as evaluations do. A
// proposal still running after a minute (or half its deadline) gets a line
// on stderr.
#pragma once

#include "campaign/campaign.hpp"
#include "campaign/engine.hpp"
#include "evaluation/exec_worker.hpp"
#include "plugin/registry.hpp"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mfal::campaign {

// Whether the campaign's proposals run in a worker process.
bool proposals_isolated(const Campaign &c);

// The proposer of method `m` in a worker process, started (and set up) now.
// `costs`: the level costs the run charges. Throws RuntimeError when no
// worker can start or set up (the worker's own message: a plugin that does
// not load, a config the acquisition refuses). `stop`: when set, looked at
// every 100 ms while a proposal runs; once true, the worker is killed and
// the proposal throws Interrupted (system.hpp).
std::unique_ptr<Proposer> make_isolated_proposer(const Campaign &c, const MethodSpec &m,
                                                 const std::vector<double> &costs,
                                                 const plugin::Registry &registry, uint64_t seed,
                                                 const std::atomic<bool> *stop = nullptr);

// In mfal-worker, for a setup with a "proposer" member: builds the
// proposer, then serves proposals on `fd` until the socket closes. The
// process's exit status (0: closed; 2: the setup or a frame was malformed).
int serve_proposals(const evaluation::WorkerSetup &setup, int fd);

nlohmann::json to_json(const Observations &o);
// Throws (nlohmann or std::runtime_error) for a malformed document.
Observations observations_from_json(const nlohmann::json &j);

}  // namespace mfal::campaign
