// Evaluations on MPI ranks (built only when CMake finds MPI): rank 0 drives
// the engines and writes the journals, ranks 1 .. K-1 evaluate. Every rank
// runs the same `mfal run` command line and loads the same campaigns, so a
// request names its campaign by position; requests and results travel as
// the journal's JSON lines. The engine decides from q alone (engine.hpp),
// so the results equal the single-process run's. A rank that dies takes
// the mpirun job down with it (OpenMPI's default); the journals hold every
// result that came back, and `--resume` runs only the evaluations that were
// in flight.
#pragma once

#include "campaign/campaign.hpp"
#include "campaign/evaluation_pool.hpp"
#include "plugin/registry.hpp"

#include <memory>
#include <vector>

namespace mfal::campaign::mpi {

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

// Rank 0: the worker ranks, lent to one run at a time. Destruction tells
// every worker to stop (also when rank 0 fails, so mpirun never hangs).
class Workers {
 public:
  explicit Workers(const Session &session);
  ~Workers();
  Workers(const Workers &) = delete;
  Workers &operator=(const Workers &) = delete;
  // The pool of one run of campaigns[campaign_index]; at most one at a time.
  std::unique_ptr<EvaluationPool> pool(size_t campaign_index);

 private:
  int size_;
};

// Ranks 1 ..: evaluates requests for `campaigns` until rank 0 says stop.
void serve(const std::vector<Campaign> &campaigns, const plugin::Registry &registry);

}  // namespace mfal::campaign::mpi
