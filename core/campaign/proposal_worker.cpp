#include "campaign/proposal_worker.hpp"

#include "campaign/model_step.hpp"
#include "campaign/stall_watch.hpp"
#include "campaign/system.hpp"
#include "common/errors.hpp"
#include "evaluation/shared_note.hpp"
#include "evaluation/worker_process.hpp"
#include "evaluation/worker_protocol.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>

#include <poll.h>
#include <unistd.h>

namespace mfal::campaign {

using nlohmann::json;
namespace ev = mfal::evaluation;

bool proposals_isolated(const Campaign &c) { return c.evaluation.isolation != Isolation::in_process; }

json to_json(const Observations &o) {
  json phases = json::array(), pending = json::array();
  for (const Phase p : o.phase) phases.push_back(to_string(p));
  for (const Request &r : o.pending) pending.push_back(to_json(r));
  return {{"x", o.x},           {"level", o.level},         {"y", o.y},
          {"predicates", o.predicates}, {"phase", phases},  {"iteration", o.iteration},
          {"index", o.index},   {"pending", pending},       {"asking", o.asking},
          {"search_index", o.search_index}};
}

Observations observations_from_json(const json &j) {
  Observations o;
  o.x = j.at("x").get<std::vector<std::vector<double>>>();
  o.level = j.at("level").get<std::vector<uint32_t>>();
  o.y = j.at("y").get<std::vector<double>>();
  o.predicates = j.at("predicates").get<std::vector<std::vector<double>>>();
  for (const auto &p : j.at("phase")) {
    const auto phase = parse_phase(p.get<std::string>());
    if (!phase) throw std::runtime_error("unknown phase " + p.dump());
    o.phase.push_back(*phase);
  }
  o.iteration = j.at("iteration").get<std::vector<int>>();
  o.index = j.at("index").get<std::vector<size_t>>();
  for (const auto &r : j.at("pending")) o.pending.push_back(request_from_json(r));
  o.asking = j.at("asking").get<size_t>();
  o.search_index = j.at("search_index").get<std::vector<size_t>>();
  const size_t n = o.y.size();
  if (o.x.size() != n || o.level.size() != n || o.predicates.size() != n || o.phase.size() != n ||
      o.iteration.size() != n || o.index.size() != n)
    throw std::runtime_error("observations of unequal lengths");
  return o;
}

namespace {

using Clock = std::chrono::steady_clock;

class IsolatedProposer final : public Proposer {
 public:
  IsolatedProposer(std::string acquisition, std::filesystem::path binary, std::string setup,
                   std::optional<double> deadline, const std::atomic<bool> *stop)
      : acquisition_(std::move(acquisition)), binary_(std::move(binary)), setup_(std::move(setup)),
        deadline_(deadline), stop_(stop) {
    if (const auto why = start()) throw RuntimeError(*why);
  }
  ~IsolatedProposer() override {
    if (worker_.pid > 0) stop(true);
  }
  IsolatedProposer(const IsolatedProposer &) = delete;
  IsolatedProposer &operator=(const IsolatedProposer &) = delete;

  Proposal propose(const Observations &data, int iteration, uint64_t seed) override {
    const std::string task = json{{"iteration", iteration}, {"seed", seed}, {"data", to_json(data)}}.dump();
    std::string retried;  // why the proposal is on its second worker
    for (;;) {
      if (worker_.pid < 0) {
        if (const auto why = start()) throw RuntimeError(name() + " could not start: " + *why + retried);
      }
      note_.clear();
      if (!ev::protocol::send_frame(worker_.fd, task)) {
        // The worker died between proposals (nothing of ours was running): a fresh one gets it.
        stop(false);
        if (const auto why = start()) throw RuntimeError(name() + " could not start: " + *why);
        if (!ev::protocol::send_frame(worker_.fd, task))
          throw RuntimeError(name() + ": a fresh worker process could not take the proposal: " +
                             ev::describe_status(stop(true), "the proposal"));
      }
      const Answer a = await();
      if (a.reply) return decode(*a.reply);
      if (a.outside_kill && retried.empty()) {
        retried = " (on its second worker process: the first " + a.why + ")";
        std::cerr << "mfal: " << name() << ": " << a.why
                  << ", not by mfal and not by a fault of the plugin (the OOM killer, an operator?); the proposal "
                     "runs again on a fresh worker process\n";
        continue;
      }
      throw RuntimeError(name() + ": " + a.why + retried);
    }
  }

 private:
  struct Answer {
    std::optional<std::string> reply;
    std::string why;  // no reply: what happened
    bool outside_kill = false;
  };

  std::string name() const { return "the acquisition '" + acquisition_ + "' (in its worker process)"; }

  // Nothing when the worker is ready, else why not (it is then stopped).
  std::optional<std::string> start() {
    const ev::Connected c = ev::spawn_connected(binary_, note_.fd());
    worker_.pid = c.pid;
    worker_.fd = c.fd;
    ev::protocol::send_frame(worker_.fd, setup_);  // a worker that died already is seen below
    const auto reply = ev::protocol::receive_frame(worker_.fd, Clock::now() + ev::kWorkerSetupTimeout);
    if (reply && reply->empty()) return std::nullopt;
    bool killed_here = false;
    const int status = stop(reply.has_value(), &killed_here);
    if (reply) return "the worker process could not set up: " + *reply;
    if (killed_here)
      return "the worker process did not set up within " + std::to_string(ev::kWorkerSetupTimeout.count()) +
             " s (killed)";
    return ev::describe_status(status, "its setup") + note_.where();
  }

  int stop(bool kill_first, bool *killed_here = nullptr) {
    return ev::end_worker(worker_, kill_first, killed_here);
  }

  // The worker's reply to the proposal just sent, or how it ended without one.
  Answer await() {
    const auto started = Clock::now();
    const auto until = deadline_ ? std::optional<Clock::time_point>(
                                       started + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(*deadline_)))
                                 : std::nullopt;
    double next_note = deadline_ ? std::min(kProposalNoteAfter, *deadline_ / 2.0) : kProposalNoteAfter;
    for (;;) {
      if (stop_ && stop_->load()) {
        // Ctrl-C: the proposal is abandoned with its worker (nothing of it
        // is in the journal; a resume asks for it again).
        stop(true);
        throw Interrupted("interrupted");
      }
      const auto now = Clock::now();
      if (until && now >= *until) {
        stop(true);
        return {std::nullopt,
                "no proposal within " + seconds_text(*deadline_) +
                    " s (evaluation.proposal_timeout); the worker process was killed" + note_.where(),
                false};
      }
      const double running = std::chrono::duration<double>(now - started).count();
      if (running >= next_note) {
        std::cerr << "mfal: a proposal of " << name() << " has been running for " << seconds_text(running) << " s; "
                  << (deadline_ ? "it is stopped after " + seconds_text(*deadline_) + " s (evaluation.proposal_timeout)"
                                : std::string("it has no deadline (evaluation.proposal_timeout is null)"))
                  << "\n";
        next_note *= 2.0;
      }
      // Slices of at most 100 ms: a worker whose socket a grandchild keeps
      // open is still noticed when it dies.
      auto wake = now + std::chrono::milliseconds(100);
      if (until) wake = std::min(wake, *until);
      pollfd p{worker_.fd, POLLIN, 0};
      const int ms = static_cast<int>(
          std::max<long long>(1, std::chrono::duration_cast<std::chrono::milliseconds>(wake - now).count() + 1));
      const int n = ::poll(&p, 1, ms);
      if (n < 0 && errno != EINTR) throw RuntimeError(std::string("proposal worker: poll failed: ") + std::strerror(errno));
      if (n <= 0) {
        if (!ev::has_died(worker_.pid)) continue;
        const int status = stop(false);
        return {std::nullopt, ev::describe_status(status, "the proposal") + note_.where(),
                ev::killed_from_outside(status)};
      }
      // A frame has started: it is written at once, so a second is plenty.
      bool oversized = false;
      auto frame = ev::protocol::receive_frame(worker_.fd, Clock::now() + std::chrono::seconds(1), &oversized);
      if (frame) return {std::move(frame), "", false};
      if (oversized) {
        stop(true);
        return {std::nullopt,
                "the worker process sent a frame longer than the protocol allows (something in it wrote to its "
                "socket, descriptor 3); mfal killed it",
                false};
      }
      bool killed_here = false;
      const int status = stop(false, &killed_here);
      return {std::nullopt, ev::describe_status(status, "the proposal") + note_.where(),
              !killed_here && ev::killed_from_outside(status)};
    }
  }

  Proposal decode(const std::string &reply) {
    const json j = json::parse(reply, nullptr, /*allow_exceptions=*/false);
    if (j.is_object() && j.contains("error") && j.at("error").is_string())
      throw RuntimeError(j.at("error").get<std::string>());  // the in-process message, as it was
    try {
      Proposal p;
      p.x = j.at("x").get<std::vector<double>>();
      p.level = j.at("level").get<uint32_t>();
      p.fit_time = j.at("fit_time").get<double>();
      p.acq_time = j.at("acq_time").get<double>();
      if (j.contains("level_scale"))
        for (const auto &name : j.at("level_scale")) p.level_scales.push_back(model::parse_level_scale(name.get<std::string>()));
      return p;
    } catch (const json::exception &) {
      stop(true);  // a worker that garbles its replies serves no more
      throw RuntimeError(name() + ": the worker process sent a malformed proposal (killed)");
    }
  }

  std::string acquisition_;
  std::filesystem::path binary_;
  std::string setup_;
  std::optional<double> deadline_;
  const std::atomic<bool> *stop_;  // when set and true: stop (Ctrl-C)
  ev::SharedNote note_;  // the plugin call the worker is in (kept across restarts)
  ev::WorkerProcess worker_;  // its note is note_
};

}  // namespace

std::unique_ptr<Proposer> make_isolated_proposer(const Campaign &c, const MethodSpec &m,
                                                 const std::vector<double> &costs,
                                                 const plugin::Registry &registry, uint64_t seed,
                                                 const std::atomic<bool> *stop) {
  const auto method = static_cast<size_t>(&m - c.methods.data());
  if (method >= c.methods.size()) throw RuntimeError("make_isolated_proposer: a method of another campaign");
  // The run's hash: the worker refuses to propose for a campaign that parses into another run.
  const json proposer{{"method", method}, {"seed", seed}, {"costs", costs}, {"run_hash", run_hash(c, m, seed)}};
  return std::make_unique<IsolatedProposer>(m.acquisition, ev::exec_worker_binary(),
                                            ev::encode_setup(c, registry, proposer), c.evaluation.proposal_timeout, stop);
}

int serve_proposals(const ev::WorkerSetup &setup, int fd) {
  std::unique_ptr<System> system;
  std::unique_ptr<Proposer> proposer;
  try {
    const json &p = setup.proposer;
    const size_t method = p.at("method").get<size_t>();
    if (method >= setup.campaign.methods.size()) throw InputError("worker setup: no method " + std::to_string(method));
    const MethodSpec &m = setup.campaign.methods[method];
    if (p.contains("run_hash") && p.at("run_hash") != run_hash(setup.campaign, m, p.at("seed").get<uint64_t>()))
      throw InputError("worker setup: the campaign parses into another run than the one mfal proposes for (was it "
                       "changed in memory after parsing?)");
    system = std::make_unique<System>(setup.campaign, setup.registry);
    ProposerSpace space = proposer_space(*system);
    space.costs = p.at("costs").get<std::vector<double>>();  // measured ones are the host's figures
    if (space.costs.size() != system->num_levels()) throw InputError("worker setup: costs of another system");
    proposer = make_proposer(setup.campaign, m, space, setup.registry, p.at("seed").get<uint64_t>());
  } catch (const std::exception &e) {
    ev::protocol::send_frame(fd, e.what());
    return 2;
  }
  if (!ev::protocol::send_frame(fd, "")) return 0;
  for (;;) {
    const auto frame = ev::protocol::receive_frame(fd);
    if (!frame) return 0;
    json reply;
    try {
      const json task = json::parse(*frame);
      const Observations data = observations_from_json(task.at("data"));
      const int iteration = task.at("iteration").get<int>();
      const uint64_t seed = task.at("seed").get<uint64_t>();
      try {
        const Proposal p = proposer->propose(data, iteration, seed);
        reply = {{"x", p.x}, {"level", p.level}, {"fit_time", p.fit_time}, {"acq_time", p.acq_time}};
        for (model::LevelScale s : p.level_scales) reply["level_scale"].push_back(model::level_scale_name(s));
      } catch (const std::exception &e) {
        reply = {{"error", e.what()}};  // what the engine would catch in process
      }
    } catch (const std::exception &) {
      return 2;  // a malformed frame: the host sees the worker end
    }
    if (!ev::protocol::send_frame(fd, reply.dump(-1, ' ', false, json::error_handler_t::replace))) return 0;
  }
}

}  // namespace mfal::campaign
