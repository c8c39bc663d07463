#include "campaign/mpi_workers.hpp"

#include "campaign/journal.hpp"
#include "campaign/system.hpp"
#include "common/errors.hpp"

#include <mpi.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <map>
#include <string>
#include <thread>

namespace mfal::campaign::mpi {
namespace {

using nlohmann::json;

enum Tag : int { kEvaluate = 1, kResult = 2, kStop = 3 };

void send(const json &j, int to, int tag) {
  const std::string text = j.dump();
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

// Receives one message matching (from, tag); returns its source and text.
// Polls with short sleeps rather than MPI_Probe, which spins a core for
// as long as an evaluation takes (every idle rank would burn one).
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

class RankPool final : public EvaluationPool {
 public:
  RankPool(int size, size_t campaign) : campaign_(campaign) {
    for (int r = size - 1; r >= 1; --r) idle_.push_back(r);
  }
  size_t free_slots() const override { return idle_.size(); }
  void submit(const Request &request) override {
    if (idle_.empty()) throw RuntimeError("mpi: no idle worker rank");
    const int rank = idle_.back();
    idle_.pop_back();
    send({{"campaign", campaign_}, {"request", to_json(request)}}, rank, kEvaluate);
    busy_.emplace(rank, request);
  }
  std::pair<Request, EvalResult> wait_any() override {
    if (busy_.empty()) throw RuntimeError("mpi: nothing in flight");
    const auto [rank, text] = receive(MPI_ANY_SOURCE, kResult);
    const auto it = busy_.find(rank);
    if (it == busy_.end()) throw RuntimeError("mpi: a result from rank " + std::to_string(rank) + ", which had no request");
    Request request = it->second;
    busy_.erase(it);
    idle_.push_back(rank);
    const json j = json::parse(text);
    if (j.contains("error"))
      throw RuntimeError("rank " + std::to_string(rank) + ": " + j.at("error").get<std::string>());
    return {std::move(request), evaluation_from_json(j).result};
  }

 private:
  size_t campaign_;
  std::vector<int> idle_;
  std::map<int, Request> busy_;
};

}  // namespace

Session::Session() {
  int ready = 0;
  MPI_Initialized(&ready);
  if (!ready) MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() { MPI_Finalize(); }

Workers::Workers(const Session &session) : size_(session.size()) {}

Workers::~Workers() {
  for (int r = 1; r < size_; ++r) send(json::object(), r, kStop);
}

std::unique_ptr<EvaluationPool> Workers::pool(size_t campaign_index) {
  return std::make_unique<RankPool>(size_, campaign_index);
}

void serve(const std::vector<Campaign> &campaigns, const plugin::Registry &registry) {
  std::map<size_t, std::unique_ptr<System>> systems;  // built on first use
  for (;;) {
    int tag = 0;
    const auto [from, text] = receive(0, MPI_ANY_TAG, &tag);
    if (tag == kStop) return;
    json reply;
    try {
      const json j = json::parse(text);
      const size_t k = j.at("campaign").get<size_t>();
      const Request r = request_from_json(j.at("request"));
      auto &system = systems[k];
      if (!system) system = std::make_unique<System>(campaigns.at(k), registry);
      reply = to_json(Evaluation{r.index, r, system->evaluate(r.x, r.level, r.seed)});
    } catch (const std::exception &e) {
      reply = {{"error", e.what()}};
    }
    send(reply, from, kResult);
  }
}

}  // namespace mfal::campaign::mpi
