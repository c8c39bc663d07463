#include "evaluation/mpi_ranks.hpp"

#include "campaign/journal.hpp"
#include "campaign/system.hpp"
#include "common/errors.hpp"
#include "evaluation/in_process.hpp"

#include <mpi.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <string>
#include <thread>

namespace mfal::evaluation::mpi {
namespace {

using nlohmann::json;

enum Tag : int { kEvaluate = 1, kResult = 2, kStop = 3 };

void send(const json &j, int to, int tag) {
  const std::string text = j.dump();
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

// Receives one message matching (from, tag); returns its source and text.
// Polls with short sleeps rather than MPI_Probe, which spins a core for as
// long as an evaluation takes (every idle rank would burn one).
std::pair<int, std::string> receive(int from, int tag, int *out_tag = nullptr) {
  MPI_Status status;
  for (int arrived = 0;;) {
    MPI_Iprobe(from, tag, MPI_COMM_WORLD, &arrived, &status);
    if (arrived) break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string text(static_cast<size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (out_tag) *out_tag = status.MPI_TAG;
  return {status.MPI_SOURCE, std::move(text)};
}

// A task as a journal request line, and an outcome as an evaluation line.
json task_json(const Task &t) {
  campaign::Request r;
  r.index = t.ticket;
  r.x = t.x;
  r.level = t.level;
  r.seed = t.seed;
  return campaign::to_json(r);
}

}  // namespace

Session::Session() {
  int ready = 0;
  MPI_Initialized(&ready);
  if (!ready) MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() { MPI_Finalize(); }

RankEvaluator::RankEvaluator(const Session &session, size_t campaign)
    : campaign_(campaign), capacity_(static_cast<size_t>(session.size() - 1)) {
  for (int r = session.size() - 1; r >= 1; --r) idle_.push_back(r);
  if (idle_.empty()) throw RuntimeError("mpi: no rank to evaluate on (run with mpirun -n 2 or more)");
}

void RankEvaluator::submit(Task task) {
  if (idle_.empty()) throw RuntimeError("mpi: submit with every rank busy");
  const int rank = idle_.back();
  idle_.pop_back();
  send({{"campaign", campaign_}, {"task", task_json(task)}}, rank, kEvaluate);
  busy_.emplace(rank, task.ticket);
}

Outcome RankEvaluator::wait_any() {
  if (busy_.empty()) throw RuntimeError("mpi: wait_any with nothing in flight");
  const auto [rank, text] = receive(MPI_ANY_SOURCE, kResult);
  const auto it = busy_.find(rank);
  if (it == busy_.end()) throw RuntimeError("mpi: a result from rank " + std::to_string(rank) + ", which had no task");
  const uint64_t ticket = it->second;
  busy_.erase(it);
  idle_.push_back(rank);
  const json j = json::parse(text);
  if (j.contains("error")) throw RuntimeError("rank " + std::to_string(rank) + ": " + j.at("error").get<std::string>());
  return {ticket, campaign::evaluation_from_json(j).result};
}

void stop_workers(const Session &session) {
  for (int r = 1; r < session.size(); ++r) send(json::object(), r, kStop);
}

void serve(const std::vector<campaign::Campaign> &campaigns, const plugin::Registry &registry) {
  std::map<size_t, std::unique_ptr<campaign::System>> systems;  // built on first use
  for (;;) {
    int tag = 0;
    const auto [from, text] = receive(0, MPI_ANY_TAG, &tag);
    if (tag == kStop) return;
    json reply;
    try {  // a host error (not a plugin fault) goes back to rank 0 as an error
      const json j = json::parse(text);
      const size_t k = j.at("campaign").get<size_t>();
      const campaign::Request r = campaign::request_from_json(j.at("task"));
      auto &system = systems[k];
      if (!system) system = std::make_unique<campaign::System>(campaigns.at(k), registry);
      reply = campaign::to_json(campaign::Evaluation{r.index, r, run_guarded(*system, {r.index, r.x, r.level, r.seed})});
    } catch (const std::exception &e) {
      reply = {{"error", e.what()}};
    }
    send(reply, from, kResult);
  }
}

}  // namespace mfal::evaluation::mpi
