// Evaluations on MPI ranks (built only when CMake finds MPI): rank 0 drives
// the engines and writes the journals, ranks 1 .. K-1 evaluate. Every rank
// runs the same `mfal run` command line and loads the same campaigns, so a
// task names its campaign by position; tasks and outcomes travel as journal
// JSON. The engine decides from the batch q alone (campaign/engine.hpp), so
// the results equal the single-process run's.
//
// The evaluator ranks are one pool shared by every run of a suite: runs go
// in parallel on rank 0, and a task goes to whichever rank is free. A rank
// evaluates through the campaign's own evaluator (worker processes unless
// isolation is "in-process"), so a plugin fault is the same failed outcome
// as in a single process. A rank that dies is noticed by its silence (a
// busy rank sends a heartbeat every kHeartbeat): after `silence` without
// one, its task goes to another rank, and a late result of it is dropped —
// evaluations are pure functions of (x, level, seed), so a false alarm
// costs only time. That needs a launcher that keeps the job running when a
// rank dies (`mpirun --enable-recovery`, `srun --no-kill`); without it the
// launcher ends the job, the journals hold every result that came back, and
// `--resume` runs only the evaluations that were in flight.
#pragma once

#include "campaign/campaign.hpp"
#include "evaluation/evaluator.hpp"
#include "plugin/registry.hpp"

#include <chrono>
#include <cstddef>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace mfal::evaluation::mpi {

// How often a busy rank says it is alive.
inline constexpr std::chrono::milliseconds kHeartbeat{250};

// MPI_Init_thread (serialised calls: several run threads share rank 0's
// link) on construction, MPI_Finalize on destruction unless a rank may be
// dead (finalising would wait for it forever).
class Session {
 public:
  Session();
  ~Session();
  Session(const Session &) = delete;
  Session &operator=(const Session &) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  void skip_finalize() { finalize_ = false; }

 private:
  int rank_ = 0, size_ = 1;
  bool finalize_ = true;
};

// Rank 0: the evaluator ranks, shared by the runs; thread-safe.
class RankPool {
 public:
  // silence: seconds without a heartbeat after which a busy rank is taken
  // for dead.
  RankPool(Session &session, double silence);
  // Evaluator ranks at the start.
  size_t ranks() const { return ranks_; }
  // The evaluator of one run of campaigns[campaign].
  std::unique_ptr<Evaluator> evaluator(size_t campaign);
  // Tells every rank to stop (call it however rank 0 leaves, so mpirun never
  // hangs); when a rank fell silent, no rank finalises.
  void stop();

 private:
  friend class RankEvaluator;
  struct Work {
    size_t run = 0, campaign = 0;
    Task task;
  };
  struct Busy {
    Work work;
    std::chrono::steady_clock::time_point heard;
  };
  using Lock = std::unique_lock<std::mutex>;
  // Under the lock: reads every message that has arrived, takes silent
  // ranks for dead (their work queued again, first), hands queued work to
  // idle ranks.
  void pump(const Lock &);
  void dispatch(const Lock &);
  void take_for_dead(int rank, const Lock &);

  Session &session_;
  size_t ranks_;
  std::chrono::duration<double> silence_;
  std::mutex mutex_;
  std::vector<int> idle_;
  std::map<int, Busy> busy_;
  std::set<int> silent_;  // taken for dead; back in the pool once its (dropped) result comes
  std::deque<Work> queue_;
  std::map<size_t, std::deque<Outcome>> done_;  // by run
  std::map<size_t, std::string> errors_;        // by run: a host error on a rank
  size_t runs_ = 0;
  bool stopped_ = false;
};

// Ranks 1 ..: evaluates tasks for `campaigns` until rank 0 says stop.
void serve(Session &session, const std::vector<campaign::Campaign> &campaigns, const plugin::Registry &registry);

}  // namespace mfal::evaluation::mpi
