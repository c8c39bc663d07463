// Evaluations on MPI ranks (built only when CMake finds MPI): rank 0 drives
// the engines and writes the journals, ranks 1 .. K-1 evaluate. Every rank
// runs the same `mfal run` command line and loads the same campaigns, so a
// task names its campaign by position; tasks and outcomes travel as journal
// JSON. The engine decides from the batch q alone (campaign/engine.hpp), so
// the results equal the single-process run's. A plugin fault on a rank is a
// failed outcome (run_guarded, as in process); a rank that dies takes the
// mpirun job down with it (OpenMPI's default): the journals hold every
// result that came back, and `--resume` runs only the evaluations that were
// in flight.
#pragma once

#include "campaign/campaign.hpp"
#include "evaluation/evaluator.hpp"
#include "plugin/registry.hpp"

#include <map>
#include <memory>
#include <vector>

namespace mfal::evaluation::mpi {

// MPI_Init on construction, MPI_Finalize on destruction.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session &) = delete;
  Session &operator=(const Session &) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

// Rank 0: the evaluator of one run of campaigns[campaign], over ranks
// 1 .. size-1 (capacity size-1). One at a time: runs under MPI go one after
// the other.
class RankEvaluator : public Evaluator {
 public:
  RankEvaluator(const Session &session, size_t campaign);
  size_t capacity() const override { return capacity_; }
  size_t in_flight() const override { return busy_.size(); }
  void submit(Task task) override;
  Outcome wait_any() override;

 private:
  size_t campaign_, capacity_;
  std::vector<int> idle_;
  std::map<int, uint64_t> busy_;  // rank -> ticket
};

// Rank 0, when it is done (also on failure, so mpirun never hangs): tells
// every other rank to stop.
void stop_workers(const Session &session);

// Ranks 1 ..: evaluates tasks for `campaigns` until rank 0 says stop.
void serve(const std::vector<campaign::Campaign> &campaigns, const plugin::Registry &registry);

}  // namespace mfal::evaluation::mpi
